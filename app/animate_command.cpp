// metavol animate: the scene's animation with volume preservation (paper Sect. 2 Steps 2 to 4, Sect. 4).
#include "animate_outputs.h"
#include "animate_report.h"
#include "command_common.h"
#include "commands.h"
#include "graph/duty_coefficients.h"
#include "metered_job.h"
#include "wall_clock.h"

#include "error.h"
#include "io/atomic_file.h"
#include "preserve/animation.h"
#include "preserve/frame_csv.h"
#include "scene/npy_file.h"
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
    std::string positionsPath;  // --positions: every ball's centre at every frame, from a .npy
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

#ifdef METAVOL_WITH_MESH
// Writes a preserved frame's mesh and scene, and warns when its mesh volume is off what the models allow.
void exportFrame(FrameSeriesExporter& exporter, const FrameResult& f, const PreservingAnimation& animation,
                 ExportReport& report)
{
    // Frame 0's estimated relative error stands for every frame's.
    const FrameCrossCheck& c = exporter.addPreservedFrame(f, animation.leafEdge(), animation.latticeError());
    if (c.withinExpectedError)
        return;
    ++report.misses;
    std::cerr << "metavol animate: warning: frame " << f.frame << ": the mesh "
              << (c.closed
                      ? "volume " + human(*c.volumeCgal) + " differs from the frame's volume " + human(f.totalVolume) +
                            " by more than the " + human(c.allowedDifference) + " the error models allow"
                      : std::string("is not closed; its volume is not measured"))
              << "\n";
}
#endif

int run(const AnimateOptions& o)
{
    ThreadLimit limit(o.common.threads);
    Scene scene = loadScene(o.common); // before the job: its progress counts kernel terms, not parsing
    if (!o.positionsPath.empty())
        usePositions(scene, readPositionsNpy(o.positionsPath), o.positionsPath);
    MeteredJob job(o.termBudget, "animate", o.quiet);
    PreserveOptions options = optionsFrom(o, scene);
    options.meter = &job.meter;
    const auto start = Clock::now();
    PreservingAnimation animation(scene, options);
    ExportReport exported;
#ifdef METAVOL_WITH_MESH
    std::unique_ptr<FrameSeriesExporter> exporter;
    if (!o.exportDir.empty()) {
        FrameExportOptions exportOptions;
        exportOptions.extraction.grid.resolution = o.exportResolution;
        exporter = std::make_unique<FrameSeriesExporter>(o.exportDir, scene, exportOptions);
    }
    const StoppedRunReport stopped([&] { return exporter ? exporter->leftBehind() : std::string(); });
#else
    if (!o.exportDir.empty())
        throw InputError("--export: this metavol was built without the mesh module (VTK and CGAL)");
#endif

    std::string setsCsv = setsCsvHeader();
    // The axis columns only for a scene with capsules: a point scene's table has no columns it cannot fill.
    const BallColumns axes = ballColumnsOf(scene);
    std::string ballsCsv = ballsCsvHeader(axes);
    AnimateTotals totals;
    while (!animation.finished()) {
        const FrameResult f = animation.next();
        totals.add(f, options.mode, o.control);
#ifdef METAVOL_WITH_MESH
        if (exporter)
            exportFrame(*exporter, f, animation, exported);
#endif
        if (!o.csvPath.empty())
            appendSetRows(setsCsv, f);
        if (!o.paramsPath.empty())
            appendBallRows(ballsCsv, f, axes);
        // The frames left cost about what the frames so far did: that is the progress bar's whole.
        job.meter.setExpected(double(job.meter.terms()) * animation.frames() / (f.frame + 1));
        job.meter.throwIfStopped();
    }
    bool exportedAny = false;
#ifdef METAVOL_WITH_MESH
    if (exporter) {
        exporter->finish();
        exported = {o.exportDir, exporter->frames().size(), exporter->seriesPath(), exported.misses};
        exportedAny = true;
    }
#endif
    writeAnimationTables(o.csvPath, setsCsv, o.paramsPath, ballsCsv);

    const double seconds = secondsSince(start);
    const AnimateRun report{scene,  o.common.scenePath, options, animation, totals, exportedAny ? &exported : nullptr,
                            seconds};
    if (o.common.json)
        std::cout << animateJson(report).dump(2) << "\n";
    else
        printAnimateSummary(report, std::cout);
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
    cmd->add_option("--positions", o->positionsPath,
                    "every ball's centre at every frame from a NumPy .npy of shape (frames, balls, 3), float32 or "
                    "float64, as numpy.save writes a simulation's positions; replaces the scene's tracks and frames");
    cmd->add_option("--csv", o->csvPath,
                    "per frame and set: frame,set,balls,target,volume,rel_error,mu,evaluations,seconds");
    cmd->add_option("--params", o->paramsPath,
                    "per frame and ball: frame,ball,x,y,z,radius,density,weight,set (and axis_x,axis_y,axis_z "
                    "for a scene with capsules)");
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
