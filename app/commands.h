#pragma once
#include <CLI/CLI.hpp>

#include <functional>

namespace mv::app {

// Each subcommand registers itself on the app and returns the action to run when it is chosen.
using Action = std::function<int()>;

Action addVolumeCommand(CLI::App& app);
Action addGraphCommand(CLI::App& app);
Action addAnimateCommand(CLI::App& app);
Action addMeshCommand(CLI::App& app);
Action addGuiCommand(CLI::App& app);
Action addRenderCommand(CLI::App& app);

// The action for a bare `metavol`: the window on the default scene, or a summary without a GUI build.
int runDefault(int argc, char** argv);

} // namespace mv::app
