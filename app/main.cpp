// metavol: the one executable. Subcommands as in docs/cli.md; with no arguments, the window.
#include "commands.h"
#include "error.h"
#include "version.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

// Exit codes of the contract: 0 success, 2 bad input or options, 1 any other failure.
constexpr int kExitBadInput = 2;
constexpr int kExitFailure = 1;
// A job stopped by Ctrl+C or SIGTERM: the shells' 128 + SIGINT, so a script tells it from a failure.
constexpr int kExitInterrupted = 130;

using Commands = std::vector<std::pair<CLI::App*, mv::app::Action>>;

// Every subcommand this build has, each with the action that runs it once parsed.
Commands addCommands(CLI::App& app)
{
    using namespace mv::app;
    Commands commands;
    auto add = [&](Action (*factory)(CLI::App&)) {
        const size_t before = app.get_subcommands({}).size();
        Action action = factory(app);
        commands.emplace_back(app.get_subcommands({}).at(before), std::move(action));
    };
    add(addVolumeCommand);
    add(addGraphCommand);
    add(addAnimateCommand);
#ifdef METAVOL_WITH_MESH
    add(addMeshCommand);
#endif
#ifdef METAVOL_WITH_GUI
    add(addGuiCommand);
    add(addRenderCommand);
#else
    app.footer("This build has no window (configured with -DMETAVOL_GUI=OFF): the subcommands gui and render "
               "are not in it.");
#endif

    return commands;
}

// CLI11 answers a mistyped subcommand with "A subcommand is required"; this names it and the known ones.
// Returns true when name is a subcommand of this build.
bool knownSubcommand(const CLI::App& app, const std::string& name)
{
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
        found = found || sub->get_name() == name;
        known += (known.empty() ? "" : ", ") + sub->get_name();
    }
#ifndef METAVOL_WITH_GUI
    if (!found && (name == "gui" || name == "render")) {
        std::cerr << "metavol: '" << name << "' needs the window, which this build leaves out "
                  << "(configured with -DMETAVOL_GUI=OFF); rebuild with -DMETAVOL_GUI=ON\n";
        return false;
    }
#endif
    if (!found) {
        std::cerr << "metavol: unknown subcommand '" << name << "' (known: " << known << ")\n";
        std::cerr << "Run 'metavol --help' for the subcommands, 'metavol SUBCOMMAND --help' for their options.\n";
        return false;
    }
    return true;
}

// Runs the parsed subcommand; every failure becomes one line on stderr and the contract's exit code.
int runParsed(const Commands& commands)
{
    try {
        for (const auto& [cmd, action] : commands)
            if (cmd->parsed())
                return action();
    } catch (const mv::BudgetRefused& e) { // a valid request, but too much work for its budget: not bad input
        std::cerr << "metavol: " << e.what() << "\n";
        return kExitFailure;
    } catch (const mv::InputError& e) {
        std::cerr << "metavol: " << e.what() << "\n";
        return kExitBadInput;
    } catch (const mv::Interrupted& e) {
        std::cerr << "metavol: " << e.what() << "\n";
        return kExitInterrupted;
    } catch (const mv::Error& e) {
        std::cerr << "metavol: " << e.what() << "\n";
        return kExitFailure;
    } catch (const std::bad_alloc&) {
        std::cerr << "metavol: out of memory\n";
        return kExitFailure;
    } catch (const std::exception& e) {
        std::cerr << "metavol: " << e.what() << "\n";
        return kExitFailure;
    }
    return kExitFailure;
}

// `metavol FILE`, as `paraview FILE` and `blender FILE` do: a first argument that is no subcommand nor option
// but names a file opens it (in the window; without one, its volume). The arguments with that subcommand put in.
std::vector<std::string> withFileCommand(int argc, char** argv, const CLI::App& app)
{
    std::vector<std::string> args(argv, argv + argc);
    if (argc < 2 || argv[1][0] == '-')
        return args;
    for (const CLI::App* sub : app.get_subcommands({}))
        if (sub->get_name() == argv[1])
            return args;
    std::error_code ec;
    if (std::filesystem::is_regular_file(argv[1], ec)) {
#ifdef METAVOL_WITH_GUI
        args.insert(args.begin() + 1, "gui");
#else
        args.insert(args.begin() + 1, "volume");
#endif
    }
    return args;
}

} // namespace

int main(int argc, char** argv)
{
    using namespace mv::app;
    if (argc == 1)
        return runDefault(argc, argv);

    CLI::App app{"MetaVol: volume-preserving metaball liquids (Tong, Kaneda and Yamashita 2002)", "metavol"};
    app.require_subcommand(0, 1);
    app.set_help_all_flag("--help-all", "help for every subcommand");
    bool version = false;
    app.add_flag("--version", version, "print the version and exit");
    app.footer("metavol SCENE.json, with no subcommand, opens the scene as metavol gui SCENE.json does.");
    const Commands commands = addCommands(app);
    std::vector<std::string> args = withFileCommand(argc, argv, app);
    if (args[1][0] != '-' && !knownSubcommand(app, args[1]))
        return kExitBadInput;
    try {
        std::vector<std::string> reversed(args.rbegin(), args.rend() - 1);
        app.parse(reversed);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "metavol: " << e.what() << "\n";
        std::cerr << "Run 'metavol --help' for the subcommands, 'metavol SUBCOMMAND --help' for their options.\n";
        return kExitBadInput;
    }

    if (version) {
        std::cout << "metavol " << mv::kVersion << "\n";
        return 0;
    }
    if (app.get_subcommands().empty()) {
        std::cerr << "metavol: a subcommand is required\n";
        std::cerr << "Run 'metavol --help' for the subcommands, 'metavol SUBCOMMAND --help' for their options.\n";
        return kExitBadInput;
    }
    return runParsed(commands);
}
