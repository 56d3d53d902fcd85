#pragma once
#include "preserve/animation.h"
#include "preserve/edit_step.h"
#include "scene/scene.h"

#include <memory>
#include <optional>
#include <vector>

namespace mv::ui {

// One drag of a ball in the window, from the press to the release: the balls it began from, the undo key
// that merges its moves into one step, and the re-solved frame shown until the series is computed again.
class DragSession {
public:
    void begin(const std::vector<Ball>& shown);
    void end();
    bool active() const { return active_; }
    // Consecutive moves with the same key merge into one undo step; each drag has its own.
    int undoKey() const;

    // Sect. 2 on a hand edit: the dragged balls take the scene's centres at frame, and each set is re-solved to
    // keep the volume it had when the drag began, measured at the first move. The result is kept for that
    // frame.
    void resolve(const Scene& scene, int frame, PreserveOptions options, double leafEdge);
    // On release, the last move solved again on the full lattice (leafEdge; 0: chosen from the tolerance),
    // so the target and the volume shown after the drag are those of the series, not of the preview's
    // coarser lattice. Nothing to do if no move was resolved.
    void settle(const Scene& scene, int frame, PreserveOptions options, double leafEdge);
    // The last re-solved frame, if it is this one.
    const FrameResult* resultAt(int frame) const;
    // Drops the re-solved frame (the series for the edited scene replaces it).
    void forget() { result_.reset(); }
    // Wall time of the last re-solve.
    double lastResolveSeconds() const { return lastResolveSeconds_; }

private:
    std::vector<Ball> draggedBalls(const Scene& scene, int frame) const;

    bool active_ = false;
    int serial_ = 0;
    std::vector<Ball> before_;
    std::unique_ptr<EditStep> step_; // from before_, with the options of the drag's first move
    std::optional<FrameResult> result_;
    int resultFrame_ = -1;
    double lastResolveSeconds_ = 0;
};

} // namespace mv::ui
