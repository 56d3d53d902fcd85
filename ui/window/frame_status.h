#pragma once
#include "preserve/animation.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"

class QLabel;
class QStatusBar;

namespace mv::ui {

// The status bar's permanent fields for the frame shown: the volume with its certified bounds, the mesh's
// volume and the preservation's worst error, the number of sets, the time the frame took, and what the frame
// left out (FrameSnapshot::notice).
class FrameStatus {
public:
    explicit FrameStatus(QStatusBar* bar);

    // result: the preserved frame shown, or null (keyframed balls); preview: the cheaper picture of a drag or
    // of playback (previewParameters), which the status bar names.
    void show(const FrameSnapshot& snapshot, const FrameResult* result, double frameSeconds, bool preview);

private:
    QLabel* volume_;
    QLabel* preserve_;
    QLabel* sets_;
    QLabel* time_;
    QLabel* notice_; // FrameSnapshot::notice, when there is one
    QLabel* preview_;
};

} // namespace mv::ui
