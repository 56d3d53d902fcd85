// metavol render: the 3D view offscreen, the picture the window shows (docs/cli.md).
#ifdef METAVOL_WITH_GUI
#include "command_common.h"
#include "commands.h"

#include "error.h"
#include "preserve/animation.h"
#include "ui/view/layer.h"
#include "ui/view/offscreen_render.h"
#include "ui/view/video_export.h"

#include <iostream>
#include <regex>

namespace mv::app {

namespace {

struct RenderOptions {
    CommonOptions common;
    std::string size = "1200x800";
    std::string layers;
    std::string out;
    std::string video;
    int depth = -1;
    int depthLimit = -1;
    bool wireframe = false;
    bool criteria = false;
};

// The preserved animation, every frame as the window draws it, as an Ogg Theora video.
int renderVideo(const Scene& scene, const ui::RenderRequest& picture, const std::string& path)
{
    PreservingAnimation animation(scene, preserveOptionsOf(scene));
    std::vector<FrameResult> frames;
    frames.reserve(size_t(animation.frames()));
    for (int k = 0; k < animation.frames(); ++k)
        frames.push_back(animation.next());
    ui::VideoRequest request;
    request.width = picture.width;
    request.height = picture.height;
    request.layers = picture.layers;
    request.depthLimit = picture.depthLimit;
    request.parameters = picture.parameters;
    ui::writeVideo(scene, frames, request, path);
    std::cout << "wrote " << frames.size() << " frames (" << request.framesPerSecond << " per second) to " << path
              << "\n";
    return 0;
}

int run(RenderOptions& o)
{
    const std::regex sizePattern(R"((\d{1,5})x(\d{1,5}))");
    std::smatch m;
    if (!std::regex_match(o.size, m, sizePattern))
        throw InputError("--size " + o.size + ": expected WxH, e.g. 1200x800");
    ui::RenderRequest request;
    request.width = std::stoi(m[1]);
    request.height = std::stoi(m[2]);
    if (request.width < 16 || request.height < 16 || request.width > 8192 || request.height > 8192)
        throw InputError("--size " + o.size + ": width and height must be between 16 and 8192");
    if (!o.layers.empty())
        request.layers = ui::parseLayers(o.layers);
    if (o.out.empty() == o.video.empty())
        throw InputError("render: give one of --out FILE.png and --video FILE.ogv");
    if (!o.out.empty() && (o.out.size() < 4 || o.out.substr(o.out.size() - 4) != ".png"))
        throw InputError("--out " + o.out + ": the file must end in .png");
    if (!o.video.empty() && (o.video.size() < 4 || o.video.substr(o.video.size() - 4) != ".ogv"))
        throw InputError("--video " + o.video + ": the file must end in .ogv (Ogg Theora)");
    if (o.depth >= 0)
        request.parameters.subdivision.depth = o.depth;
    request.depthLimit = o.depthLimit;
    request.influenceWireframe = o.wireframe;
    request.criteria = o.criteria;
    request.frame = o.common.frame;
    const Scene scene = loadScene(o.common);
    if (!o.video.empty())
        return renderVideo(scene, request, o.video);
    ui::renderScenePng(scene, request, o.out);
    return 0;
}

} // namespace

Action addRenderCommand(CLI::App& app)
{
    auto o = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand("render", "render the 3D view offscreen to a PNG or the animation to a video "
                                                 "(needs an X display, e.g. xvfb-run -a)");
    addSceneArgument(*cmd, o->common);
    addFrameOption(*cmd, o->common);
    cmd->add_option("--size", o->size, "image size in pixels, WxH")->capture_default_str();
    cmd->add_option("--layers", o->layers,
                    "comma-separated layers to draw (default: centres,influence,edges,cube,legend); any of " +
                        ui::layerList());
    cmd->add_option("--depth", o->depth, "subdivision depth of the octree and the volume (window default 6)")
        ->check(CLI::Range(0, 12));
    cmd->add_option("--depth-limit", o->depthLimit,
                    "octree layer: show the subdivision as it stood after this level (default: all levels)")
        ->check(CLI::Range(0, 40));
    cmd->add_flag("--criteria", o->criteria,
                  "the octree under range (Fig. 2), interval (Sect. 3.1) and tight (Sect. 3.2) side by side, with "
                  "their cell counts");
    cmd->add_flag("--wireframe", o->wireframe, "influence spheres as wireframe instead of translucent");
    cmd->add_option("--out", o->out, "PNG file to write (one frame)");
    cmd->add_option("--video", o->video,
                    "Ogg Theora video (.ogv) to write instead: every frame of the preserved animation, 24 per "
                    "second, with --size and --layers");
    return [o] { return run(*o); };
}

} // namespace mv::app
#endif // METAVOL_WITH_GUI
