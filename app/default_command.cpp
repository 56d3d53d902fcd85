// A bare `metavol`: the window on the bundled default scene; without a GUI build, a summary of it.
#include "command_common.h"
#include "commands.h"

#include <iostream>

#ifdef METAVOL_WITH_GUI
#include "ui/window/gui.h"
#endif

namespace mv::app {

int runDefault(int argc, char** argv)
{
    const std::string scene = defaultScenePath();
#ifdef METAVOL_WITH_GUI
    ui::GuiOptions options;
    options.scenePath = scene;
    options.bundledFolder = dataDirectory();
    try {
        return ui::runGui(argc, argv, options);
    } catch (const std::exception& e) {
        // main's handler covers subcommands only; a bare metavol reports here.
        std::cerr << "metavol: " << e.what() << "\n";
        return 1;
    }
#else
    std::cerr << "metavol: no window in this build; the default scene " << scene << ":\n";
    CLI::App app{"metavol", "metavol"};
    Action action = addVolumeCommand(app);
    std::vector<std::string> args = {scene, "--rel-error", "1e-4"};
    app.get_subcommand("volume")->parse(args);
    return action();
#endif
}

} // namespace mv::app
