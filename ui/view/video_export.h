#pragma once
#include "preserve/animation.h"
#include "scene/scene.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/layer.h"
#include "ui/view/scene_view.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace mv::ui {

struct VideoRequest {
    int width = 1280; // pixels; Theora's 4:2:0 colour wants even sizes (odd ones are rounded down)
    int height = 720;
    int framesPerSecond = 24;         // the paper's animations are made at 24
    LayerSet layers;                  // the window's defaults
    int depthLimit = -1;              // octree levels shown; -1: all recorded
    std::optional<CameraPose> camera; // the window's view; none: framed as `metavol render` frames a scene
    ViewParameters parameters;
};

// Called before each frame with (frame, frames); false cancels.
using VideoProgress = std::function<bool(int, int)>;

// Writes the scene's animation as an Ogg Theora video (.ogv), one picture per frame drawn as the view draws
// it, atomically: a reader sees the old file or the whole new one, and a cancelled or failed run leaves the
// old one. frames: the preserved frames, whose adjusted balls are drawn (empty: the keyframed balls).
// Returns false when cancelled. Needs an X display (Xvfb will do); throws Error without one, IoError when the
// file cannot be written.
bool writeVideo(const Scene& scene, const std::vector<FrameResult>& frames, const VideoRequest& request,
                const std::string& path, const VideoProgress& progress = {});

} // namespace mv::ui
