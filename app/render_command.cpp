// metavol render: the 3D view offscreen, the picture the window shows (docs/cli.md).
#ifdef METAVOL_WITH_GUI
#include "command_common.h"
#include "commands.h"

#include "error.h"
#include "ui/offscreen_render.h"

#include <iostream>
#include <regex>

namespace mv::app {

namespace {

struct RenderOptions {
    CommonOptions common;
    std::string size = "1200x800";
    std::string layers;
    std::string out;
    int depth = -1;
    int depthLimit = -1;
    bool wireframe = false;
    bool criteria = false;
};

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
    if (o.out.size() < 4 || o.out.substr(o.out.size() - 4) != ".png")
        throw InputError("--out " + o.out + ": the file must end in .png");
    if (o.depth >= 0)
        request.parameters.subdivision.depth = o.depth;
    request.depthLimit = o.depthLimit;
    request.influenceWireframe = o.wireframe;
    request.criteria = o.criteria;
    request.frame = o.common.frame;
    const Scene scene = loadScene(o.common);
    ui::renderScenePng(scene, request, o.out);
    return 0;
}

} // namespace

Action addRenderCommand(CLI::App& app)
{
    auto o = std::make_shared<RenderOptions>();
    CLI::App* cmd = app.add_subcommand("render", "render the 3D view offscreen to a PNG (needs an X display, e.g. "
                                                 "xvfb-run -a)");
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
    cmd->add_option("--out", o->out, "PNG file to write")->required();
    return [o] { return run(*o); };
}

} // namespace mv::app
#endif // METAVOL_WITH_GUI
