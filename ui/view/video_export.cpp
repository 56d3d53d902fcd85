#include "ui/view/video_export.h"

#include "error.h"
#include "io/atomic_file.h"
#include "ui/frame/compute_snapshot.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/layer.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>

#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdlib>

namespace mv::ui {

namespace {

// Theora's quality from 0 (smallest) to 2 (best): slides want the best.
constexpr int kTheoraQuality = 2;

} // namespace

bool writeVideo(const Scene& scene, const std::vector<FrameResult>& frames, const VideoRequest& request,
                const std::string& path, const VideoProgress& progress)
{
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
        throw Error("video: no X display (DISPLAY is not set); run under xvfb-run -a");
    if (!QFileInfo(QString::fromStdString(path)).absoluteDir().exists())
        throw IoError(path + ": no such folder");
    const int count = frames.empty() ? std::max(1, scene.animation.frames) : int(frames.size());
    ViewParameters parameters = request.parameters;
    parameters.surface = request.layers[Layer::Surface];

    SceneView view;
    view.setLayers(request.layers);
    view.setDepthLimit(request.depthLimit < 0 ? 1 << 20 : request.depthLimit);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(std::max(16, request.width & ~1), std::max(16, request.height & ~1));
    window->SetMultiSamples(0);
    window->AddRenderer(view.renderer());
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();

    // The encoder writes a file as it goes: into a folder of its own, moved into place whole at the end.
    QTemporaryDir scratch;
    if (!scratch.isValid())
        throw IoError(path + ": no temporary folder for the video (" + scratch.errorString().toStdString() + ")");
    const std::string partial = QDir(scratch.path()).filePath("video.ogv").toStdString();
    vtkNew<vtkOggTheoraWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->SetFileName(partial.c_str());
    writer->SetRate(request.framesPerSecond);
    writer->SetQuality(kTheoraQuality);
    writer->Start();
    for (int k = 0; k < count; ++k) {
        if (progress && !progress(k, count)) {
            writer->End();
            return false;
        }
        const std::vector<Ball> balls = frames.empty() ? std::vector<Ball>{} : adjustedBalls(frames[size_t(k)]);
        view.setSnapshot(scene, computeSnapshot(scene, k, parameters, frames.empty() ? nullptr : &balls));
        if (k == 0)
            request.camera ? view.setCameraPose(*request.camera) : view.resetCamera();
        view.render();
        grab->Modified();
        writer->Write();
    }
    writer->End();
    if (writer->GetError())
        throw IoError(path + ": the Theora encoder failed");
    writeFileAtomically(path, readWholeFile(partial));
    return true;
}

} // namespace mv::ui
