// A bare `metavol`: until the window lands, a summary of the bundled default scene.
#include "command_common.h"
#include "commands.h"

#include <iostream>

namespace mv::app {

int runDefault(int argc, char** argv)
{
    const std::string scene = defaultScenePath();
    std::cerr << "metavol: no window in this build; the default scene " << scene << ":\n";
    CLI::App app{"metavol", "metavol"};
    Action action = addVolumeCommand(app);
    std::vector<std::string> args = {scene, "--rel-error", "1e-4"};
    app.get_subcommand("volume")->parse(args);
    return action();
}

} // namespace mv::app
