#include "ui/offscreen_render.h"

#include "error.h"
#include "io/atomic_file.h"
#include "ui/frame_snapshot.h"
#include "ui/scene_view.h"

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <cstdlib>

namespace mv::ui {

void renderScenePng(const Scene& scene, const RenderRequest& request, const std::string& path)
{
    // Without a display VTK's X window aborts the process; a message is better.
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
        throw Error("render: no X display (DISPLAY is not set); run under xvfb-run -a");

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

    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->WriteToMemoryOn();
    writer->Write();
    vtkUnsignedCharArray* bytes = writer->GetResult();
    if (!bytes || bytes->GetNumberOfTuples() == 0)
        throw IoError(path + ": PNG encoding failed");
    writeFileAtomically(path, std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                          size_t(bytes->GetNumberOfTuples())));
}

} // namespace mv::ui
