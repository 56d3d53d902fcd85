#include "ui/window/drag_session.h"

#include "preserve/edit_step.h"
#include "ui/window/scene_edit_command.h"
#include "wall_clock.h"

#include <chrono>

namespace mv::ui {

void DragSession::begin(const std::vector<Ball>& shown)
{
    active_ = true;
    before_ = shown;
    step_.reset();
}

void DragSession::end()
{
    active_ = false;
    ++serial_;
    before_.clear();
    step_.reset();
}

int DragSession::undoKey() const
{
    return kMergeDragBase + (serial_ & 0xfffff);
}

void DragSession::resolve(const Scene& scene, int frame, PreserveOptions options, double leafEdge)
{
    if (!active_ || before_.size() != scene.balls.size())
        return;
    const auto start = Clock::now();
    if (!step_)
        step_ =
            std::make_unique<EditStep>(scene, before_, previewOptions(std::move(options), leafEdge, scene, before_));
    result_ = step_->to(draggedBalls(scene, frame));
    lastResolveSeconds_ = secondsSince(start);
    resultFrame_ = frame;
}

void DragSession::settle(const Scene& scene, int frame, PreserveOptions options, double leafEdge)
{
    if (!active_ || !step_ || before_.size() != scene.balls.size())
        return;
    options.eps = leafEdge;
    result_ = preserveEdit(scene, before_, draggedBalls(scene, frame), std::move(options));
    resultFrame_ = frame;
}

std::vector<Ball> DragSession::draggedBalls(const Scene& scene, int frame) const
{
    std::vector<Ball> after = before_;
    const std::vector<Ball> keyed = scene.ballsAtFrame(frame);
    for (size_t i = 0; i < after.size(); ++i)
        after[i].center = keyed[i].center;
    return after;
}

const FrameResult* DragSession::resultAt(int frame) const
{
    return result_ && resultFrame_ == frame ? &*result_ : nullptr;
}

} // namespace mv::ui
