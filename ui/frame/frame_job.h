#pragma once
#include "ui/frame/compute_snapshot.h"
#include "ui/frame/frame_budget.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"

#include <functional>

class QEventLoop;
class QWidget;

namespace mv::ui {

// Computes a frame's snapshot off the GUI thread while the window stays live. To its caller it is
// a plain call that returns the snapshot. For the first half second it waits without processing events, as a
// plain call would; after that a window-modal progress dialog names the part being computed and the kernel terms summed
// so far, and its Cancel stops the frame's work: the frame is then drawn without the parts that were stopped, and its
// notice says so. Each part runs on the frame's work budget (FrameBudget).
class FrameJob {
public:
    explicit FrameJob(QWidget* parent) : parent_(parent) {}

    // Throws what computeSnapshot throws (an unknown kernel). A preview (a drag or playback step) is cheap and
    // is computed on this thread, on the same budget.
    FrameSnapshot run(const Scene& scene, int frame, const ViewParameters& parameters, const std::vector<Ball>* balls,
                      bool preview = false);
    // While run() waits, events are processed: a refresh that arrives then must wait for it.
    bool running() const { return running_; }

private:
    // Past the quiet half second: a window-modal progress dialog with Cancel, events processed until done().
    void waitWithProgress(QEventLoop& loop, FrameBudget& budget, int frame, const std::function<bool()>& done);

    QWidget* parent_;
    bool running_ = false;
};

} // namespace mv::ui
