// metavol_error_estimate_bench: how far --rel-error's promise holds (not run by ctest). For every scene of the
// benchmark family (tests/bench/scene_family.h) and targets 1e-3 to 1e-6 it runs error control and compares
// the volume with the independent ray oracle's (tests/oracle), then prints per target: the worst ratio of
// true to requested error, the share of runs whose true error lands in [target / 30, target], the share
// whose estimated error covers the true one, the worst under-estimate and the time. Exit 1 when some true
// error passes its target.
// Usage: metavol_error_estimate_bench [--small] [--rows] [--certified] [NAME ...]
//   --small leaves out the scenes over 2,000 balls; --rows prints every run; NAME picks scenes by name.
#include "fixtures/scene_family.h"
#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "wall_clock.h"

#include "field/kernel.h"
#include "volume/error_control.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

using namespace mv;

constexpr double kTargets[] = {1e-3, 1e-4, 1e-5, 1e-6};
// A run asked for E should land with a true error in [E / kLandingWindow, E]: below it, the run refined
// further than the request needed.
constexpr double kLandingWindow = 30;

struct Tally {
    int runs = 0, covered = 0, over = 0, unconverged = 0;
    int landed = 0; // true error in [target / kLandingWindow, target]
    double worstRatio = 0, worstUnder = 1, seconds = 0;
};

double reference(const test::FamilyScene& s)
{
    const oracle::OracleScene scene = oracle::oracleScene(s.kernel, s.threshold, s.reference);
    return s.copies * oracle::cachedRayVolume(scene, s.referenceTolerance, oracle::referencesFile(), s.name);
}

} // namespace

int main(int argc, char** argv)
{
    bool small = false, rows = false, certified = false;
    std::vector<std::string> names;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--small"))
            small = true;
        else if (!std::strcmp(argv[i], "--rows"))
            rows = true;
        else if (!std::strcmp(argv[i], "--certified"))
            certified = true;
        else
            names.emplace_back(argv[i]);
    }
    std::vector<test::FamilyScene> family = test::sceneFamily(!small);
    if (!names.empty())
        std::erase_if(family, [&](const test::FamilyScene& s) {
            return std::find(names.begin(), names.end(), s.name) == names.end();
        });
    std::map<double, Tally, std::greater<>> tally;
    std::printf("# metavol_error_estimate_bench: %zu scenes, --rel-error%s against the ray oracle (to 1e-8; "
                "the turned square sheets, grids and clusters to 1e-6, compared at targets 1e-3 and 1e-4)\n\n",
                family.size(), certified ? " --certified" : "");
    if (rows)
        std::printf(
            "| scene | balls | target | depth | true error | estimated | s | |\n|---|---|---|---|---|---|---|---|\n");
    for (const test::FamilyScene& s : family) {
        const double truth = reference(s);
        const Field field(s.balls, kernelByName(s.kernel), s.threshold);
        for (double target : kTargets) {
            if (target < 100 * s.referenceTolerance || target < s.smallestTarget)
                continue; // the reference could decide the comparison, or the run would take too long
            ErrorControlOptions control;
            control.relError = target;
            control.certified = certified;
            const auto start = Clock::now();
            const ControlledVolume v = refineToRelativeError(field, SubdivisionOptions{}, control);
            const double seconds = secondsSince(start);
            const double error = std::fabs(v.estimate.volume - truth) / truth;
            const double estimate = v.estimate.estimatedError / truth;
            Tally& t = tally[target];
            ++t.runs;
            t.seconds += seconds;
            t.covered += estimate >= error;
            t.unconverged += !v.converged;
            if (v.converged) {
                t.worstRatio = std::max(t.worstRatio, error / target);
                t.over += error > target;
                t.landed += error <= target && error >= target / kLandingWindow;
            }
            if (estimate < error)
                t.worstUnder = std::max(t.worstUnder, estimate > 0 ? error / estimate : INFINITY);
            if (rows)
                std::printf("| %s | %zu | %.0e | %d | %.2e | %.2e | %.3f | %s |\n", s.name.c_str(), s.balls.size(),
                            target, v.result.depth, error, estimate, seconds,
                            !v.converged       ? "not converged"
                            : error > target   ? "OVER THE TARGET"
                            : error > estimate ? "under-estimated"
                                               : "");
            std::fflush(stdout);
        }
    }
    std::printf("\n| target | runs | worst true / target | true error in [E/%g, E] | estimate covers | "
                "worst under-estimate | not converged | time (s) |\n"
                "|---|---|---|---|---|---|---|---|\n",
                kLandingWindow);
    int over = 0;
    for (const auto& [target, t] : tally) {
        std::printf("| %.0e | %d | %.2f | %.0f %% | %.0f %% | %.2fx | %d | %.1f |\n", target, t.runs, t.worstRatio,
                    100.0 * t.landed / t.runs, 100.0 * t.covered / t.runs, t.worstUnder, t.unconverged, t.seconds);
        over += t.over;
    }
    return over > 0 ? 1 : 0;
}
