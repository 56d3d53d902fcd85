// metavol gui [SCENE]: the window (docs/cli.md).
#ifdef METAVOL_WITH_GUI
#include "command_common.h"
#include "commands.h"

#include "ui/window/gui.h"

namespace mv::app {

namespace {

struct GuiCommandOptions {
    std::string scenePath;
    std::string screenshot;
    int frame = 0;
    std::string layers;
    bool noPreserve = false;
    std::string raiseDock;
    int lecture = 0;
};

} // namespace

Action addGuiCommand(CLI::App& app)
{
    auto o = std::make_shared<GuiCommandOptions>();
    CLI::App* cmd = app.add_subcommand("gui", "open the window, on SCENE or on the bundled default scene");
    cmd->add_option("scene", o->scenePath, "scene file (metavol-scene JSON); default: " + defaultScenePath());
    cmd->add_option("--screenshot", o->screenshot,
                    "save a PNG of the whole window once the preserved frames are computed, and quit");
    cmd->add_option("--raise", o->raiseDock,
                    "panel brought to the front: balls, sets (or components), matrices, parameters, "
                    "octree, volume_plot");
    cmd->add_option("--lecture", o->lecture, "open in lecture mode at step N (1..6; F6 steps on, Esc leaves)")
        ->check(CLI::Range(1, 6));
    cmd->add_flag("--no-preserve", o->noPreserve, "start with volume preservation off");
    cmd->add_option("--frame", o->frame, "frame shown first")->check(CLI::NonNegativeNumber);
    cmd->add_option("--layers", o->layers, "layers shown (as for metavol render --layers)");
    return [o] {
        ui::GuiOptions g;
        g.scenePath = o->scenePath.empty() ? defaultScenePath() : o->scenePath;
        g.bundledFolder = dataDirectory();
        g.screenshotPath = o->screenshot;
        g.frame = o->frame;
        g.preserve = !o->noPreserve;
        g.raiseDock = o->raiseDock;
        g.lectureStep = o->lecture;
        g.layers = o->layers;
        char name[] = "metavol";
        char* argv[] = {name, nullptr};
        int argc = 1;
        return ui::runGui(argc, argv, g);
    };
}

} // namespace mv::app
#endif // METAVOL_WITH_GUI
