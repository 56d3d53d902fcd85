// metavol volume: the volume of {F > 0} by recursive subdivision (paper Sect. 3).
#include "command_common.h"
#include "commands.h"

#include "error.h"
#include "graph/metaball_graph.h"
#include "volume/error_control.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <map>

namespace mv::app {

namespace {

struct VolumeOptions {
    CommonOptions common;
    double eps = 0;
    int depth = -1;
    double relError = 0;
    std::string criterion = "tight";
    std::string leaf = "quadratic";
    uint64_t cellBudget = kDefaultCellBudget;
    bool quiet = false;
};

const std::map<std::string, Criterion> kCriteria = {
    {"tight", Criterion::Tight}, {"range", Criterion::Range}, {"interval", Criterion::Interval}};
const std::map<std::string, LeafRule> kLeafRules = {
    {"half", LeafRule::Half}, {"linear", LeafRule::Linear}, {"quadratic", LeafRule::Quadratic}};

constexpr double kDefaultRelError = 1e-4;

nlohmann::json resultJson(const VolumeResult& r, const VolumeOptions& o)
{
    nlohmann::json j;
    j["volume"] = r.volume;
    j["lower"] = r.lower;
    j["upper"] = r.upper;
    j["cells"] = {{"inside", r.cells.inside}, {"undetermined", r.cells.undetermined}, {"visited", r.cells.visited}};
    j["evaluations"] = r.evaluations;
    j["seconds"] = r.seconds;
    j["ball_terms"] = r.ballTerms;
    j["depth"] = r.depth;
    j["leaf_edge"] = r.leafEdge;
    j["criterion"] = o.criterion;
    j["leaf"] = o.leaf;
    return j;
}

void printSummary(const Scene& scene, const Field& field, const VolumeResult& r, const VolumeOptions& o,
                  const ControlledVolume* controlled)
{
    std::cout << "scene " << o.common.scenePath << ": " << scene.balls.size() << " balls, " << scene.kernel
              << " kernel, T0 = " << human(scene.threshold) << ", frame " << o.common.frame << "\n";
    std::cout << "volume " << human(r.volume) << "  (encloses: " << human(r.lower) << " <= V <= " << human(r.upper)
              << ")\n";
    if (controlled)
        std::cout << "estimated relative error " << human(r.volume != 0 ? controlled->estimatedError / r.volume : 0)
                  << (controlled->converged ? "" : "  (NOT converged: " + controlled->stopReason + ")") << "\n";
    std::cout << "depth " << r.depth << ", finest cell " << human(r.leafEdge) << "; cells: " << r.cells.inside
              << " inside, " << r.cells.undetermined << " undetermined, " << r.cells.visited << " visited; "
              << r.evaluations << " field evaluations; " << human(r.seconds) << " s (" << o.criterion << ", leaf "
              << o.leaf << ")\n";
    const Box b = field.bounds();
    if (!b.empty())
        std::cout << "influence bounds [" << human(b.lo.x()) << ", " << human(b.hi.x()) << "] x [" << human(b.lo.y())
                  << ", " << human(b.hi.y()) << "] x [" << human(b.lo.z()) << ", " << human(b.hi.z()) << "]\n";
    const Partition sets = connectedComponents(buildMetaballGraph(field.balls()));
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

int run(VolumeOptions& o, CLI::App& cmd)
{
    const int chosen = int(o.eps > 0) + int(o.depth >= 0) + int(o.relError > 0);
    if (chosen > 1)
        throw InputError("--eps, --depth and --rel-error exclude each other: give one");
    if (chosen == 0)
        o.relError = kDefaultRelError;
    ThreadLimit limit(o.common.threads);
    const Scene scene = loadScene(o.common);
    const Field field = fieldAtFrame(scene, o.common.frame);
    SubdivisionOptions s;
    s.criterion = kCriteria.at(o.criterion);
    s.leaf = kLeafRules.at(o.leaf);
    s.cellBudget = o.cellBudget;
    s.eps = o.eps;
    s.depth = o.depth >= 0 ? o.depth : 8;

    VolumeResult result;
    ControlledVolume controlled;
    if (o.relError > 0) {
        ErrorControlOptions c;
        c.relError = o.relError;
        controlled = refineToRelativeError(field, s, c, [&](const VolumeResult& r, double estimate) {
            if (!o.quiet && r.cells.visited > 5'000'000)
                std::cerr << "metavol volume: depth " << r.depth << ": " << human(r.volume) << " (estimated error "
                          << human(r.volume != 0 ? estimate / r.volume : 0) << ", " << r.cells.visited
                          << " cells)\n";
        });
        result = controlled.result;
        result.volume = controlled.volume;
        if (!controlled.converged)
            std::cerr << "metavol volume: warning: " << o.common.scenePath << ": relative error "
                      << human(controlled.estimatedError / std::max(result.volume, 1e-300)) << " > " << human(o.relError)
                      << ": " << controlled.stopReason << "\n";
    } else {
        try {
            const double predicted = predictVisitedCells(field, s);
            if (predicted > double(s.cellBudget))
                throw BudgetError("this subdivision would visit about " + human(predicted) +
                                  " cells, past the budget of " + std::to_string(s.cellBudget) +
                                  " (--cell-budget); use a smaller --depth, a larger --eps or --rel-error");
            result = subdivisionVolume(field, s);
        } catch (const BudgetError& e) {
            // The engine's budget messages name no file; the contract's messages do.
            throw BudgetError(o.common.scenePath + ": " + e.what());
        }
    }

    if (o.common.json) {
        nlohmann::json j = resultJson(result, o);
        if (o.relError > 0) {
            j["rel_error_target"] = o.relError;
            j["estimated_error"] = controlled.estimatedError;
            j["converged"] = controlled.converged;
            j["extrapolated"] = controlled.extrapolated;
        }
        std::cout << j.dump(2) << "\n";
    } else {
        printSummary(scene, field, result, o, o.relError > 0 ? &controlled : nullptr);
    }
    return 0;
}

} // namespace

Action addVolumeCommand(CLI::App& app)
{
    auto o = std::make_shared<VolumeOptions>();
    CLI::App* cmd = app.add_subcommand("volume", "volume of {F > 0} by recursive subdivision (paper Sect. 3)");
    addSceneArgument(*cmd, o->common);
    addFrameOption(*cmd, o->common);
    cmd->add_option("--eps", o->eps, "smallest cell edge (scene units); cells lie on a lattice aligned to eps")
        ->check(positiveNumber());
    cmd->add_option("--depth", o->depth, "smallest cell = bounding cube / 2^D")->check(CLI::Range(0, 40));
    cmd->add_option("--rel-error", o->relError,
                    "refine depth by depth until the estimated relative error is at most R (the default, with "
                    "R = 1e-4). The error is estimated from successive depths d, d-1, d-2 (one pass gives all "
                    "three). The leaf rule's error shrinks by f = 2^p per level (p = 3 quadratic, 2 linear, 1 "
                    "half). With changes D1 = V_d - V_(d-1), D0 = V_(d-1) - V_(d-2): when D0/D1 is in "
                    "[f/1.6, 1.5 f] (the rule's h^p regime; not for half) the volume is Richardson-extrapolated "
                    "to V_d + D1/(f-1) with error max(|f D1 - D0|/((2f-1)(f-1)), |D1|/(3(f-1))), else it is "
                    "V_d with error max(|D1|/(f-1), |D0|/(f(f-1))); capped by the guaranteed "
                    "max(V - lower, upper - V). The first pass is at depth 7; evaluations and seconds count "
                    "every pass, cells the last")
        ->check(positiveNumber());
    cmd->add_option("--criterion", o->criterion,
                    "cell test: tight (Sect. 3.2, exact per-ball ranges), range (Fig. 2, influence spheres only), "
                    "interval (Sect. 3.1, natural interval arithmetic); same estimate, different work")
        ->check(CLI::IsMember({"tight", "range", "interval"}))
        ->capture_default_str();
    cmd->add_option("--leaf", o->leaf,
                    "undetermined finest cells: quadratic (the linear rule plus the first-order volume change "
                    "from F's quadratic Taylor term: error ~h^3), linear (exact volume under the plane of F's "
                    "linear model at the cell centre: ~h^2) or half (the paper's half rule: ~h)")
        ->check(CLI::IsMember({"half", "linear", "quadratic"}))
        ->capture_default_str();
    cmd->add_option("--cell-budget", o->cellBudget, "refuse or stop a job that would visit more cells than this")
        ->check(positiveNumber())
        ->capture_default_str();
    addThreadsOption(*cmd, o->common);
    cmd->add_flag("--json", o->common.json, "print the result as JSON (keys as in CLI.md)");
    cmd->add_flag("--quiet", o->quiet, "no progress on stderr");
    return [o, cmd] { return run(*o, *cmd); };
}

} // namespace mv::app
