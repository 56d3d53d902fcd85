#pragma once
#include "scene/scene.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/layer.h"

#include <string>

namespace mv::ui {

struct RenderRequest {
    int frame = 0;
    int width = 1200;    // pixels
    int height = 800;    // pixels
    LayerSet layers;     // the window's defaults
    int depthLimit = -1; // octree levels shown; -1: all recorded
    bool influenceWireframe = false;
    bool criteria = false; // the octree under range, interval and tight side by side (layers ignored)
    ViewParameters parameters;
};

// Renders the 3D view of the scene's frame offscreen, as the window draws it, and writes a PNG atomically.
// Needs an X display (Xvfb will do); throws Error without one and IoError when the file cannot be written.
void renderScenePng(const Scene& scene, const RenderRequest& request, const std::string& path);

} // namespace mv::ui
