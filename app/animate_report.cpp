#include "animate_report.h"

#include "number_text.h"
#include "preserve/frame_csv.h"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace mv::app {

namespace {

std::string weightsName(const PreserveOptions& options)
{
    return options.mode == PreserveMode::Global ? "equal" : toString(options.localWeights);
}

double secondsPerFrame(const AnimateRun& run)
{
    const int stepped = run.animation.frames() - 1;
    return stepped > 0 ? run.totals.solveSeconds / stepped : 0.0;
}

} // namespace

void AnimateTotals::add(const FrameResult& f, PreserveMode mode, const std::string& control)
{
    if (f.frame == 0)
        firstTotal = f.totalVolume;
    lastTotal = f.totalVolume;
    maxDrift = std::max(maxDrift, std::fabs(relativeDrift(firstTotal, f.totalVolume)));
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
        if (mode == PreserveMode::None)
            continue;
        if (f.frame > 0)
            worstSetError = std::max(worstSetError, std::fabs(r.relativeError()));
        if (!r.reached) {
            ++unreached;
            std::cerr << "metavol animate: warning: frame " << f.frame << ", set " << s << " (balls "
                      << joinedIndices(r.balls) << "): the target " << human(r.target)
                      << " cannot be reached with --control " << control << "; best mu " << human(r.mu) << " gives "
                      << human(r.volume) << ", a gap of " << human(r.target - r.volume) << " ("
                      << human(-r.relativeError()) << " relative)\n";
        }
    }
}

nlohmann::json animateJson(const AnimateRun& run)
{
    const PreserveOptions& options = run.options;
    const PreservingAnimation& animation = run.animation;
    const AnimateTotals& t = run.totals;
    nlohmann::json j;
    j["frames"] = animation.frames();
    j["mode"] = toString(options.mode);
    j["weights"] = weightsName(options);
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
    j["volume_first"] = t.firstTotal;
    j["volume_last"] = t.lastTotal;
    j["drift_last"] = t.driftLast();
    j["drift_max"] = t.maxDrift;
    j["worst_set_rel_error"] = t.worstSetError;
    j["unreached"] = t.unreached;
    if (run.exported)
        j["export"] = {{"folder", run.exported->folder},
                       {"frames", run.exported->frames},
                       {"series", run.exported->series},
                       {"outside_expected_error", run.exported->misses}};
    j["evaluations"] = t.evaluations;
    j["evaluations_per_solved_set"] = t.evaluationsPerSolvedSet();
    j["seconds_per_frame"] = secondsPerFrame(run);
    j["seconds"] = run.seconds;
    return j;
}

void printAnimateSummary(const AnimateRun& run, std::ostream& out)
{
    const PreserveOptions& options = run.options;
    const PreservingAnimation& animation = run.animation;
    const AnimateTotals& t = run.totals;
    out << "scene " << run.scenePath << ": " << run.scene.balls.size() << " balls, " << animation.frames()
        << " frame(s); mode " << toString(options.mode) << ", weights " << weightsName(options) << ", control "
        << toString(options.solver.control) << ", solver " << toString(options.solver.method) << ", targets "
        << toString(options.target) << ", tolerance " << human(options.solver.tolerance) << "\n";
    out << "lattice leaf edge " << human(animation.leafEdge()) << " (frame 0's estimated relative error "
        << human(animation.latticeError()) << ")\n";
    if (std::isnan(animation.trueVolumeBound()))
        out << "each set's true volume: no bound (the lattice was given with --eps, so nothing estimates its "
               "error)\n";
    else
        out << "each set's true volume stays within " << human(animation.trueVolumeBound())
            << " (relative) of its target\n";
    out << "total volume: frame 0 " << human(t.firstTotal) << ", last frame " << human(t.lastTotal) << "; drift "
        << human(t.driftLast()) << " (largest " << human(t.maxDrift) << ")\n";
    out << t.setCount << " set-frames, " << t.solvedSets << " solved, " << t.evaluations << " volume evaluations ("
        << human(t.evaluationsPerSolvedSet()) << " per solved set), " << human(1000 * secondsPerFrame(run))
        << " ms per frame; " << t.unreached << " set-frame(s) missed the target\n";
}

} // namespace mv::app
