#pragma once
#include "scene/scene.h"
#include "ui/frame/frame_budget.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"

#include <vector>

namespace mv::ui {

// Computes a frame's snapshot of the scene; throws InputError on an unknown kernel. balls (may be null)
// replaces the frame's keyframed balls, e.g. by the ones preservation adjusted. Without a budget, nothing is
// metered.
FrameSnapshot computeSnapshot(const Scene& scene, int frame, const ViewParameters& parameters,
                              const std::vector<Ball>* balls = nullptr, FrameBudget* budget = nullptr);

} // namespace mv::ui
