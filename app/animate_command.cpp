// metavol animate: the scene's animation with volume preservation (paper Sect. 2 Steps 2 to 4, Sect. 4).
#include "animate_outputs.h"
#include "command_common.h"
#include "commands.h"
#include "graph/duty_coefficients.h"
#include "metered_job.h"

#include "error.h"
#include "io/atomic_file.h"
#include "preserve/animation.h"
#include "preserve/frame_csv.h"
#ifdef METAVOL_WITH_MESH
#include "mesh/frame_series_exporter.h"
#endif

#include <nlohmann/json.hpp>

#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

namespace mv::app {

namespace {

struct AnimateOptions {
    CommonOptions common;
    std::string mode;
    std::string coefficients;
    std::string weights = toString(PreserveOptions{}.localWeights);
    std::string control = toString(SolverOptions{}.control);
    std::string solver = toString(SolverOptions{}.method);
    std::string target = toString(PreserveOptions{}.target);
    double tolerance = 0;
    int frames = 0;
    double eps = 0;
    double latticeRelError = 0;
    std::string csvPath;
    std::string paramsPath;
    std::string exportDir;      // --export: one mesh per frame and a ParaView time series
    int exportResolution = 128; // cells along the longest axis of each frame's grid
    double termBudget = double(kDefaultTermBudget);
    bool quiet = false;
};

// An option's value, checked against the enum's spellings when it was parsed.
template <typename E>
E parsed(const std::string& text)
{
    return fromString<E>(text).value();
}

std::vector<double> parseCoefficients(const std::string& text)
{
    std::string bad;
    const auto c = parseCoefficientList(text, &bad);
    if (!c)
        throw InputError("--coefficients: \"" + bad + "\" is not a number (give c0,c1,...)");
    if (const auto problem = coefficientProblem(*c))
        throw InputError("--coefficients \"" + text + "\": c_" + std::to_string(problem->index) + " " +
                         problem->reason);
    return *c;
}

PreserveOptions optionsFrom(const AnimateOptions& o, const Scene& scene)
{
    PreserveOptions p = preserveOptionsOf(scene);
    if (!o.mode.empty())
        p.mode = parsed<PreserveMode>(o.mode);
    if (!o.coefficients.empty())
        p.coefficients = parseCoefficients(o.coefficients);
    if (o.tolerance > 0)
        p.solver.tolerance = o.tolerance;
    p.localWeights = parsed<WeightScheme>(o.weights);
    p.solver.control = parsed<Control>(o.control);
    p.solver.method = parsed<SolverMethod>(o.solver);
    p.target = parsed<TargetRule>(o.target);
    p.frames = o.frames;
    p.eps = o.eps;
    if (o.latticeRelError > 0)
        p.latticeRelError = o.latticeRelError;
    return p;
}

int run(const AnimateOptions& o)
{
    ThreadLimit limit(o.common.threads);
    const Scene scene = loadScene(o.common); // before the job: its progress counts kernel terms, not parsing
    MeteredJob job(o.termBudget, "animate", o.quiet);
    PreserveOptions options = optionsFrom(o, scene);
    options.meter = &job.meter;
    const auto start = std::chrono::steady_clock::now();
    PreservingAnimation animation(scene, options);
#ifdef METAVOL_WITH_MESH
    std::unique_ptr<FrameSeriesExporter> exporter;
    if (!o.exportDir.empty()) {
        FrameExportOptions exportOptions;
        exportOptions.extraction.grid.resolution = o.exportResolution;
        exporter = std::make_unique<FrameSeriesExporter>(o.exportDir, scene, exportOptions);
    }
    const StoppedRunReport stopped([&] { return exporter ? exporter->leftBehind() : std::string(); });
    long exportMisses = 0;
#else
    if (!o.exportDir.empty())
        throw InputError("--export: this metavol was built without the mesh module (VTK and CGAL)");
#endif

    std::string setsCsv = setsCsvHeader();
    std::string ballsCsv = ballsCsvHeader();
    double firstTotal = 0, lastTotal = 0, maxDrift = 0, solveSeconds = 0, worstSetError = 0;
    long evaluations = 0, setCount = 0, solvedSets = 0, solvedEvaluations = 0, unreached = 0;
    while (!animation.finished()) {
        const FrameResult f = animation.next();
        if (f.frame == 0)
            firstTotal = f.totalVolume;
        lastTotal = f.totalVolume;
        if (firstTotal > 0)
            maxDrift = std::max(maxDrift, std::fabs(f.totalVolume - firstTotal) / firstTotal);
        if (f.frame > 0) {
            solveSeconds += f.seconds;
            evaluations += f.evaluations;
            setCount += long(f.sets.size());
        }
        for (size_t s = 0; s < f.sets.size(); ++s) {
            const SetResult& r = f.sets[s];
            if (f.frame > 0 && r.solved) {
                ++solvedSets;
                solvedEvaluations += r.evaluations;
            }
            if (f.frame > 0 && options.mode != PreserveMode::None)
                worstSetError = std::max(worstSetError, std::fabs(r.relativeError()));
            if (!r.reached && options.mode != PreserveMode::None) {
                ++unreached;
                std::cerr << "metavol animate: warning: frame " << f.frame << ", set " << s << " (balls "
                          << joinedIndices(r.balls) << "): the target " << human(r.target)
                          << " cannot be reached with --control " << o.control << "; best mu " << human(r.mu)
                          << " gives " << human(r.volume) << ", a gap of " << human(r.target - r.volume) << " ("
                          << human(-r.relativeError()) << " relative)\n";
            }
        }
#ifdef METAVOL_WITH_MESH
        if (exporter) {
            // Frame 0's estimated relative error stands for every frame's.
            const FrameCrossCheck& c = exporter->addPreservedFrame(f, animation.leafEdge(), animation.latticeError());
            if (!c.withinExpectedError) {
                ++exportMisses;
                std::cerr << "metavol animate: warning: frame " << f.frame << ": the mesh "
                          << (c.closed ? "volume " + human(*c.volumeCgal) + " differs from the frame's volume " +
                                             human(f.totalVolume) + " by more than the " + human(c.allowedDifference) +
                                             " the error models allow"
                                       : std::string("is not closed; its volume is not measured"))
                          << "\n";
            }
        }
#endif
        if (!o.csvPath.empty())
            appendSetRows(setsCsv, f);
        if (!o.paramsPath.empty())
            appendBallRows(ballsCsv, f);
        // The frames left cost about what the frames so far did: that is the progress bar's whole.
        job.meter.setExpected(double(job.meter.terms()) * animation.frames() / (f.frame + 1));
        job.meter.throwIfStopped();
    }
#ifdef METAVOL_WITH_MESH
    if (exporter)
        exporter->finish();
#endif
    writeAnimationTables(o.csvPath, setsCsv, o.paramsPath, ballsCsv);

    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int stepped = animation.frames() - 1;
    if (o.common.json) {
        nlohmann::json j;
        j["frames"] = animation.frames();
        j["mode"] = toString(options.mode);
        j["weights"] = options.mode == PreserveMode::Global ? "equal" : toString(options.localWeights);
        j["control"] = toString(options.solver.control);
        j["solver"] = toString(options.solver.method);
        j["target_rule"] = toString(options.target);
        j["tolerance"] = options.solver.tolerance;
        j["leaf_edge"] = animation.leafEdge();
        j["lattice_rel_error"] = animation.latticeError();
        if (std::isnan(animation.trueVolumeBound()))
            j["true_volume_bound"] = nullptr;
        else
            j["true_volume_bound"] = animation.trueVolumeBound();
        j["volume_first"] = firstTotal;
        j["volume_last"] = lastTotal;
        j["drift_last"] = firstTotal > 0 ? (lastTotal - firstTotal) / firstTotal : 0.0;
        j["drift_max"] = maxDrift;
        j["worst_set_rel_error"] = worstSetError;
        j["unreached"] = unreached;
#ifdef METAVOL_WITH_MESH
        if (exporter)
            j["export"] = {{"folder", o.exportDir},
                           {"frames", exporter->frames().size()},
                           {"series", exporter->seriesPath()},
                           {"outside_expected_error", exportMisses}};
#endif
        j["evaluations"] = evaluations;
        j["evaluations_per_solved_set"] = solvedSets > 0 ? double(solvedEvaluations) / double(solvedSets) : 0.0;
        j["seconds_per_frame"] = stepped > 0 ? solveSeconds / stepped : 0.0;
        j["seconds"] = seconds;
        std::cout << j.dump(2) << "\n";
    } else {
        std::cout << "scene " << o.common.scenePath << ": " << scene.balls.size() << " balls, " << animation.frames()
                  << " frame(s); mode " << toString(options.mode) << ", weights "
                  << (options.mode == PreserveMode::Global ? "equal" : toString(options.localWeights)) << ", control "
                  << toString(options.solver.control) << ", solver " << toString(options.solver.method) << ", targets "
                  << toString(options.target) << ", tolerance " << human(options.solver.tolerance) << "\n";
        std::cout << "lattice leaf edge " << human(animation.leafEdge()) << " (frame 0's estimated relative error "
                  << human(animation.latticeError()) << ")\n";
        if (std::isnan(animation.trueVolumeBound()))
            std::cout << "each set's true volume: no bound (the lattice was given with --eps, so nothing estimates its "
                         "error)\n";
        else
            std::cout << "each set's true volume stays within " << human(animation.trueVolumeBound())
                      << " (relative) of its target\n";
        std::cout << "total volume: frame 0 " << human(firstTotal) << ", last frame " << human(lastTotal) << "; drift "
                  << human(firstTotal > 0 ? (lastTotal - firstTotal) / firstTotal : 0) << " (largest "
                  << human(maxDrift) << ")\n";
        std::cout << setCount << " set-frames, " << solvedSets << " solved, " << evaluations << " volume evaluations ("
                  << human(solvedSets ? double(solvedEvaluations) / double(solvedSets) : 0) << " per solved set), "
                  << human(stepped > 0 ? 1000 * solveSeconds / stepped : 0) << " ms per frame; " << unreached
                  << " set-frame(s) missed the target\n";
    }
    return 0;
}

} // namespace

Action addAnimateCommand(CLI::App& app)
{
    auto o = std::make_shared<AnimateOptions>();
    CLI::App* cmd = app.add_subcommand("animate", "run the scene's animation with volume preservation (Sect. 2, 4)");
    addSceneArgument(*cmd, o->common);
    cmd->add_option("--mode", o->mode,
                    "none, global (equal weights, Fig. 7) or local (Sect. 4.2); default: the scene's")
        ->check(CLI::IsMember(enumNames<PreserveMode>()));
    cmd->add_option("--coefficients", o->coefficients,
                    "c0,c1,... for local mode (the rest are 0); default: the scene's");
    cmd->add_option("--weights", o->weights,
                    "local duties: walks (the paper's walk counts, G = sum c_s A^s) or hops (c indexed by the BFS "
                    "distance from the moving balls)")
        ->check(CLI::IsMember({toString(WeightScheme::Walks), toString(WeightScheme::Hops)}))
        ->capture_default_str();
    cmd->add_option("--control", o->control, "parameters mu scales: rq (the paper), q (Murta and Miller) or r")
        ->check(CLI::IsMember(enumNames<Control>()))
        ->capture_default_str();
    cmd->add_option("--tolerance", o->tolerance, "relative volume error per set and frame; default: the scene's")
        ->check(positiveNumber());
    cmd->add_option("--frames", o->frames, "frames to run (frame 0 included); default: the scene's")
        ->check(positiveNumber());
    cmd->add_option("--solver", o->solver,
                    "mu search: illinois (model first step, secant, Illinois regula falsi) or bisection (the paper)")
        ->check(CLI::IsMember(enumNames<SolverMethod>()))
        ->capture_default_str();
    cmd->add_option("--target", o->target,
                    "set targets: carried (sums of the previous targets, split by measured volumes) or measured "
                    "(the paper's V(t-1) with the t-1 parameters)")
        ->check(CLI::IsMember(enumNames<TargetRule>()))
        ->capture_default_str();
    cmd->add_option("--eps", o->eps, "leaf edge of the volume lattice (scene units); default: chosen at frame 0")
        ->check(positiveNumber());
    cmd->add_option("--lattice-rel-error", o->latticeRelError,
                    "choose the lattice by refining frame 0 to this estimated relative error (default: a sixth of the "
                    "tolerance, so that each set's true volume stays within the tolerance)")
        ->check(positiveNumber());
    cmd->add_option("--csv", o->csvPath,
                    "per frame and set: frame,set,balls,target,volume,rel_error,mu,evaluations,seconds");
    cmd->add_option("--params", o->paramsPath, "per frame and ball: frame,ball,x,y,z,radius,density,weight,set");
    cmd->add_option("--export", o->exportDir,
                    "write into DIR one mesh per frame (frame_NNNN.vtp), the ParaView time series metavol.pvd, each "
                    "frame's scene with its adjusted R and q (frame_NNNN.json) and volumes.csv (each frame's volume "
                    "against the CGAL and VTK volumes of its mesh)");
    cmd->add_option("--export-resolution", o->exportResolution,
                    "cells along the longest axis of each exported frame's grid")
        ->check(CLI::Range(4, 4096))
        ->capture_default_str();
    addTermBudgetOption(*cmd, o->termBudget);
    addThreadsOption(*cmd, o->common);
    cmd->add_flag("--json", o->common.json, "print the summary as JSON");
    cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
    return [o] { return run(*o); };
}

} // namespace mv::app
