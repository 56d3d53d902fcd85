// metavol volume: the volume of {F > 0} by recursive subdivision (paper Sect. 3).
#include "command_common.h"
#include "commands.h"
#include "metered_job.h"

#include "error.h"
#include "graph/metaball_graph.h"
#include "volume/error_control.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace mv::app {

namespace {

// --lattice: the turned and shifted lattice error control uses, or the paper's axis-aligned one.
constexpr const char* kGeneralLattice = "general";
constexpr const char* kPaperLattice = "paper";

struct VolumeOptions {
    CommonOptions common;
    double eps = 0;
    int depth = -1;
    double relError = 0;
    bool certified = false;
    std::string criterion = toString(Criterion::Tight);
    std::string leaf = toString(LeafRule::Quadratic);
    std::string lattice = kGeneralLattice;
    uint64_t cellBudget = kDefaultCellBudget;
    double termBudget = double(kDefaultTermBudget);
    bool quiet = false;
};

constexpr double kDefaultRelError = 1e-4;

// What one run reports, whichever way it was controlled.
struct Report {
    VolumeResult result; // cells, depth, lattice, evaluations and seconds
    double volume = 0;
    double lower = 0, upper = 0; // certified
    const ControlledVolume* controlled = nullptr;
};

nlohmann::json resultJson(const Report& r, const VolumeOptions& o)
{
    const VolumeResult& v = r.result;
    nlohmann::json j;
    j["volume"] = r.volume;
    j["lower"] = r.lower;
    j["upper"] = r.upper;
    j["cells_lower"] = v.cellsLower;
    j["cells_upper"] = v.cellsUpper;
    j["cells"] = {{"inside", v.cells.inside}, {"undetermined", v.cells.undetermined}, {"visited", v.cells.visited}};
    j["evaluations"] = v.evaluations;
    j["seconds"] = v.seconds;
    j["ball_terms"] = v.ballTerms;
    j["depth"] = v.depth;
    j["leaf_edge"] = v.leafEdge;
    j["criterion"] = o.criterion;
    j["leaf"] = o.leaf;
    j["lattice"] = r.controlled ? kGeneralLattice : o.lattice;
    if (const ControlledVolume* c = r.controlled) {
        j["rel_error_target"] = o.relError;
        j["estimated_error"] = c->estimate.estimatedError;
        j["converged"] = c->converged;
        j["certified"] = c->certified;
        j["passes"] = c->passes;
        if (!c->converged)
            j["stop_reason"] = c->stopReason;
    }
    return j;
}

void printSummary(const Scene& scene, const Field& field, const Report& r, const VolumeOptions& o)
{
    const VolumeResult& v = r.result;
    std::cout << "scene " << o.common.scenePath << ": " << scene.balls.size() << " balls, " << scene.kernel
              << " kernel, T0 = " << human(scene.threshold) << ", frame " << o.common.frame << "\n";
    std::cout << "volume " << human(r.volume) << "  (certified: " << human(r.lower) << " <= V <= " << human(r.upper)
              << ")\n";
    if (const ControlledVolume* c = r.controlled) {
        const double relative = r.volume != 0 ? c->estimate.estimatedError / r.volume : 0;
        std::cout << (c->certified ? "certified relative error " : "estimated relative error ") << human(relative)
                  << (c->converged ? "" : "  (NOT converged: " + c->stopReason + ")") << "\n";
    }
    std::cout << "paper's enclosure (Sect. 3, inside and undetermined cells): " << human(v.cellsLower)
              << " <= V <= " << human(v.cellsUpper) << "\n";
    std::cout << "depth " << v.depth << ", finest cell " << human(v.leafEdge) << "; cells: " << v.cells.inside
              << " inside, " << v.cells.undetermined << " undetermined, " << v.cells.visited << " visited; "
              << v.evaluations << " field evaluations; " << human(v.seconds) << " s (" << o.criterion << ", leaf "
              << o.leaf << ")\n";
    const Box b = field.bounds();
    if (!b.empty())
        std::cout << "influence bounds [" << human(b.lo.x()) << ", " << human(b.hi.x()) << "] x [" << human(b.lo.y())
                  << ", " << human(b.hi.y()) << "] x [" << human(b.lo.z()) << ", " << human(b.hi.z()) << "]\n";
    const Partition sets = connectedComponents(field.balls());
    std::cout << sets.size() << " component(s) (Sect. 4.1)";
    if (sets.size() <= 12) {
        for (const auto& set : sets) {
            std::cout << " {";
            for (size_t k = 0; k < set.size() && k < 12; ++k)
                std::cout << (k ? "," : "") << set[k];
            std::cout << (set.size() > 12 ? ",...}" : "}");
        }
    }
    std::cout << "\n";
    if (r.upper == 0)
        std::cout << "the liquid is empty: F <= 0 everywhere (T0 = " << human(scene.threshold)
                  << " is above the field's maximum)\n";
}

Report controlledRun(const Field& field, const SubdivisionOptions& s, const VolumeOptions& o, ControlledVolume& c)
{
    ErrorControlOptions control;
    control.relError = o.relError;
    control.certified = o.certified;
    c = namingScene(o.common.scenePath, [&] {
        return refineToRelativeError(field, s, control, [&](const VolumeResult& r, const DepthEstimate& e) {
            if (!o.quiet && r.cells.visited > 5'000'000)
                std::cerr << "metavol volume: leaf edge " << human(r.leafEdge) << ": " << human(e.volume) << " (error "
                          << human(e.volume != 0 ? e.estimatedError / e.volume : 0) << ", " << r.cells.visited
                          << " cells)\n";
        });
    });
    if (!c.converged)
        std::cerr << "metavol volume: warning: " << o.common.scenePath << ": relative error "
                  << human(c.estimate.estimatedError / std::max(c.estimate.volume, 1e-300)) << " > "
                  << human(o.relError) << ": " << c.stopReason << "\n";
    return Report{c.result, c.estimate.volume, c.estimate.lower, c.estimate.upper, &c};
}

Report fixedRun(const Field& field, SubdivisionOptions s, const VolumeOptions& o)
{
    s.placement = o.lattice == kPaperLattice ? paperPlacement() : generalPlacement(0);
    return namingScene(o.common.scenePath, [&] {
        const PredictedWork predicted = predictWork(field, s);
        if (predicted.cells > double(s.cellBudget))
            throw BudgetRefused("this subdivision would visit about " + human(predicted.cells) +
                                " cells, past the budget of " + std::to_string(s.cellBudget) +
                                " (--cell-budget); use a smaller --depth, a larger --eps or --rel-error");
        s.meter->setExpected(double(s.meter->terms()) + predicted.terms);
        s.meter->refuseIfPredictedOver(predicted.terms, "this subdivision");
        const VolumeResult r = subdivisionVolume(field, s);
        return Report{r, r.volume, r.lower, r.upper, nullptr};
    });
}

int run(VolumeOptions& o)
{
    const int chosen = int(o.eps > 0) + int(o.depth >= 0) + int(o.relError > 0);
    if (chosen > 1)
        throw InputError("--eps, --depth and --rel-error exclude each other: give one");
    if (o.certified && (o.eps > 0 || o.depth >= 0))
        throw InputError(
            "--certified refines until the certified bounds meet --rel-error: it excludes --eps and --depth");
    if (chosen == 0)
        o.relError = kDefaultRelError;
    ThreadLimit limit(o.common.threads);
    const Scene scene = loadScene(o.common); // before the job: its progress counts kernel terms, not parsing
    MeteredJob job(o.termBudget, "volume", o.quiet);
    const Field field = fieldAtFrame(scene, o.common.frame);
    SubdivisionOptions s;
    s.criterion = *fromString<Criterion>(o.criterion);
    s.leaf = *fromString<LeafRule>(o.leaf);
    s.cellBudget = o.cellBudget;
    s.meter = &job.meter;
    s.eps = o.eps;
    s.depth = o.depth >= 0 ? o.depth : kDefaultDepth;

    ControlledVolume controlled;
    const Report report = o.relError > 0 ? controlledRun(field, s, o, controlled) : fixedRun(field, s, o);
    if (o.common.json)
        std::cout << resultJson(report, o).dump(2) << "\n";
    else
        printSummary(scene, field, report, o);
    return 0;
}

} // namespace

Action addVolumeCommand(CLI::App& app)
{
    auto o = std::make_shared<VolumeOptions>();
    CLI::App* cmd = app.add_subcommand("volume", "volume of {F > 0} by recursive subdivision (paper Sect. 3)");
    addSceneArgument(*cmd, o->common);
    addFrameOption(*cmd, o->common);
    cmd->add_option("--eps", o->eps,
                    "smallest cell edge (scene units, rounded to 12 significant bits); one pass on a fixed lattice")
        ->check(positiveNumber());
    cmd->add_option("--depth", o->depth, "smallest cell = root cube / 2^D; one pass")->check(CLI::Range(0, kMaxDepth));
    cmd->add_option("--rel-error", o->relError,
                    "refine until the estimated relative error is at most R (the default, with R = 1e-4). Each "
                    "pass runs on two unrelated tilted lattices; the volume is their mean. The error estimate is "
                    "the larger of the mean's change from the previous level over (f - 1) (f = 2^p, p = 3 quadratic "
                    "(2 with a plane or cube), 2 linear, 1 half; or the fall seen over the last levels when smaller) "
                    "and twice the half difference of the two lattices (coarser levels' differences count a quarter "
                    "per level), and never more than the certified bounds allow. The first pass resolves the "
                    "smallest ball (cells at most R_min / 4); a pass that misses is followed by one whose finest "
                    "edge is predicted to land the estimate near 0.8 R. An estimate of 0 under a positive upper "
                    "bound is not converged. Evaluations and seconds count every pass, cells the last")
        ->check(positiveNumber());
    cmd->add_flag("--certified", o->certified,
                  "with --rel-error R: refine until the certified bounds are within R, (upper - lower) / 2 <= R * "
                  "lower, and report their midpoint: a proven error, not an estimate");
    cmd->add_option("--criterion", o->criterion,
                    "cell test: tight (Sect. 3.2, exact per-ball ranges), range (Fig. 2, influence spheres only), "
                    "interval (Sect. 3.1, natural interval arithmetic); same estimate, different work")
        ->check(CLI::IsMember(enumNames<Criterion>()))
        ->capture_default_str();
    cmd->add_option("--leaf", o->leaf,
                    "undetermined finest cells: quadratic (the linear rule plus the first-order volume change "
                    "from F's quadratic Taylor term: error ~h^3), linear (exact volume under the plane of F's "
                    "linear model at the cell centre: ~h^2) or half (the paper's half rule: ~h)")
        ->check(CLI::IsMember(enumNames<LeafRule>()))
        ->capture_default_str();
    cmd->add_option("--lattice", o->lattice,
                    "with --depth or --eps: general (a tilted lattice, as error control uses) or paper (axis "
                    "aligned, the bounding cube of the influence spheres, as the paper draws it)")
        ->check(CLI::IsMember({kGeneralLattice, kPaperLattice}))
        ->capture_default_str();
    cmd->add_option("--cell-budget", o->cellBudget, "refuse or stop a job that would visit more cells than this")
        ->check(positiveNumber())
        ->capture_default_str();
    addTermBudgetOption(*cmd, o->termBudget);
    addThreadsOption(*cmd, o->common);
    cmd->add_flag("--json", o->common.json, "print the result as JSON (keys in docs/cli.md)");
    cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
    return [o] { return run(*o); };
}

} // namespace mv::app
