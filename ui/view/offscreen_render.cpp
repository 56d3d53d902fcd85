#include "ui/view/offscreen_render.h"

#include "error.h"
#include "io/atomic_file.h"
#include "ui/frame/compute_snapshot.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/criteria_scenes.h"
#include "ui/view/layer.h"
#include "ui/view/render_window_png.h"
#include "ui/view/scene_view.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cstdlib>

namespace mv::ui {

void renderScenePng(const Scene& scene, const RenderRequest& request, const std::string& path)
{
    // Without a display VTK's X window aborts the process; a message is better.
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
        throw Error("render: no X display (DISPLAY is not set); run under xvfb-run -a");

    if (request.criteria) {
        std::array<std::unique_ptr<SceneView>, 3> views;
        vtkNew<vtkRenderWindow> window;
        window->SetOffScreenRendering(1);
        window->SetSize(request.width, request.height);
        window->SetMultiSamples(0);
        for (auto& v : views) {
            v = std::make_unique<SceneView>();
            v->setFontScale(1.7); // a third of the width: the counts must stay readable
            window->AddRenderer(v->renderer());
        }
        fillCriteriaViews(views, scene, request.frame, scene.ballsAtFrame(request.frame), request.parameters,
                          request.depthLimit, true);
        for (auto& v : views)
            v->prepareRender();
        window->Render();
        writeRenderWindowPng(window, path);
        return;
    }
    ViewParameters parameters = request.parameters;
    parameters.surface = request.layers[Layer::Surface];
    const FrameSnapshot snapshot = computeSnapshot(scene, request.frame, parameters);
    SceneView view;
    view.setLayers(request.layers);
    view.setInfluenceWireframe(request.influenceWireframe);
    view.setDepthLimit(request.depthLimit < 0 ? 1 << 20 : request.depthLimit);
    view.setSnapshot(scene, snapshot);

    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(request.width, request.height);
    window->SetMultiSamples(0);
    window->AddRenderer(view.renderer());
    view.resetCamera();
    view.render();

    writeRenderWindowPng(window, path);
}

} // namespace mv::ui
