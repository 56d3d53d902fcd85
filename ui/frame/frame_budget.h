#pragma once
#include "work_meter.h"

#include <atomic>
#include <cstdint>

namespace mv::ui {

// A 25th of the command line's default (2e8 kernel terms): each part of a frame stays within a second or two.
constexpr uint64_t kFrameTermBudget = kDefaultTermBudget / 25;

// The work budget of one frame: the octree picture, the volume and the isosurface each get their
// own share of kernel terms, so that one costly part cannot leave the others without, and a stop request
// (Cancel) reaches all three. A part its budget or Cancel stops is left out of the snapshot and named in its
// notice; the frame is still drawn.
class FrameBudget {
public:
    explicit FrameBudget(uint64_t termsPerPart = kFrameTermBudget);
    void requestStop();
    uint64_t terms() const { return picture.terms() + volume.terms() + surface.terms(); }

    enum class Stage { Graph, Picture, Volume, Surface };
    std::atomic<Stage> stage{Stage::Graph}; // what is being computed, for a progress dialog

    WorkMeter picture, volume, surface;
};

} // namespace mv::ui
