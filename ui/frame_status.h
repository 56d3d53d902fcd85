#pragma once
#include "preserve/animation.h"
#include "ui/frame_snapshot.h"

class QLabel;
class QStatusBar;

namespace mv::ui {

// The status bar's permanent fields for the frame shown: the volume with its certified bounds, the mesh's
// volume and the preservation's worst error, the number of sets and the time the frame took.
class FrameStatus {
public:
    explicit FrameStatus(QStatusBar* bar);

    // result: the preserved frame shown, or null (keyframed balls).
    void show(const FrameSnapshot& snapshot, const FrameResult* result, double frameSeconds);

private:
    QLabel* volume_;
    QLabel* preserve_;
    QLabel* sets_;
    QLabel* time_;
};

} // namespace mv::ui
