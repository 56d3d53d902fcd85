// metavol_error_estimate_bench: how honest --rel-error's estimate is (not run by ctest). For each bundled scene,
// its first and last frame as written, and targets 1e-3 to 1e-6: the depth reached, whether the value was
// extrapolated, its true error against a run refined to 1e-9 and the estimated error; then a summary.
// Usage: metavol_error_estimate_bench [scene file in data/ ...; default: every bundled scene]
#include "test_support.h"

#include "field/kernel.h"
#include "volume/error_control.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace mv;

struct Tally {
    int runs = 0, overTarget = 0, underEstimated = 0;
    double worstUnder = 1;
};

void benchScene(const std::string& file, Tally& tally)
{
    const Scene scene = test::loadData(file);
    std::vector<int> frames = {0};
    if (scene.animation.frames > 1)
        frames.push_back(scene.animation.frames - 1);
    for (int frame : frames) {
        const Field field(scene.ballsAtFrame(frame), kernelByName(scene.kernel), scene.threshold);
        ErrorControlOptions fine;
        fine.relError = 1e-9;
        fine.maxDepth = 11;
        const ControlledVolume truth = refineToRelativeError(field, SubdivisionOptions{}, fine);
        for (double target : {1e-3, 1e-4, 1e-5, 1e-6}) {
            ErrorControlOptions c;
            c.relError = target;
            const ControlledVolume v = refineToRelativeError(field, SubdivisionOptions{}, c);
            const double error = std::fabs(v.volume - truth.volume) / truth.volume;
            const double estimate = v.estimatedError / v.volume;
            ++tally.runs;
            tally.overTarget += error > target;
            if (error > estimate) {
                ++tally.underEstimated;
                tally.worstUnder = std::max(tally.worstUnder, error / estimate);
            }
            std::printf("| %s | %d | %.0e | %d | %s | %.2e | %.2e | %s |\n", file.c_str(), frame, target, v.result.depth,
                        v.extrapolated ? "extrapolated" : "plain", error, estimate,
                        error > target ? "OVER THE TARGET" : (error > estimate ? "under-estimated" : ""));
        }
    }
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> files(argv + 1, argv + argc);
    if (files.empty())
        files = {"sphere-murakami.json", "sphere-wyvill.json", "sphere-nishimura.json", "fig3-five-balls.json",
                 "fig3-animation.json", "fig6a.json", "fig6b.json", "ten-balls-one-point.json", "ten-merge.json",
                 "sheet-38.json", "drops-38.json", "default.json", "blob-1000.json"};
    std::printf("# metavol_error_estimate_bench: --rel-error's estimate against the true error (truth: 1e-9)\n\n");
    std::printf("| scene | frame | target | depth | value | true error | estimated | |\n|---|---|---|---|---|---|---|---|\n");
    Tally tally;
    for (const std::string& file : files)
        benchScene(file, tally);
    std::printf("\n%d runs: the true error passed the target in %d; the estimate fell below the true error in %d, "
                "by at most %.1fx\n",
                tally.runs, tally.overTarget, tally.underEstimated, tally.worstUnder);
    return tally.overTarget > 0 ? 1 : 0;
}
