#pragma once
#include "preserve/animation.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/volume_worker.h"

class QLabel;
class QStatusBar;

namespace mv::ui {

// The status bar's permanent fields for the frame shown, each one figure with what it is:
// - V with its certified interval (VolumeWorker), or a preview's figure marked as one;
// - the mesh's volume with its expected error, labelled as the mesh's;
// - the preservation's target and the drift from it, measured on the solver's lattice;
// - the number of sets, the time the frame took, and what the frame left out (FrameSnapshot::notice).
// Temporary messages keep a place of their own at the left, so they never run into these.
class FrameStatus {
public:
    explicit FrameStatus(QStatusBar* bar);

    // result: the preserved frame shown, or null (keyframed balls); preview: the cheaper picture of a drag or
    // of playback (previewParameters), whose figures are marked as a preview.
    void show(const FrameSnapshot& snapshot, const FrameResult* result, double frameSeconds, bool preview);
    // The certified measurement of the frame shown, a pass on the way or the last.
    void showVolume(const CertifiedVolume& volume);
    // A new measurement began; its first pass replaces this.
    void volumeStarted(double relError);
    void volumeFailed(const QString& message);

private:
    QLabel* volume_;
    QLabel* mesh_;
    QLabel* preserve_;
    QLabel* sets_;
    QLabel* time_;
    QLabel* notice_; // FrameSnapshot::notice, when there is one
};

// The status bar's texts, apart from the widgets so that tests read them as the user does.
QString certifiedVolumeText(const CertifiedVolume& v);
QString previewVolumeText(const FrameSnapshot& snapshot, const FrameResult* result);
QString meshVolumeText(const FrameSnapshot& snapshot);
// The preserved frame's target and the relative drift of the sets' total from it, both as the solver measured
// them; a preview says that its lattice is the preview's.
QString preserveText(const FrameResult& result, bool preview);

} // namespace mv::ui
