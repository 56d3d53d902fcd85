// metavol_volume_bench: issue 2's benchmark table (not run by ctest). For each bundled scene, each criterion
// and each leaf rule at the depth where the default (tight + quadratic) reaches the target: depth, estimate, bounds, cells,
// evaluations, time, true error. Beside them, --rel-error, uniform sampling and the VTK pipeline
// (vtkSampleFunction + vtkFlyingEdges3D + vtkMassProperties) at equal error.
// Usage: metavol_volume_bench [relative error, default 1e-4] [scene file in data/ ...; default: five scenes]
#include "test_support.h"

#include "field/kernel.h"
#include "volume/error_control.h"
#include "volume/octree_volume.h"
#include "volume/uniform_sampling.h"
#ifdef METAVOL_WITH_MESH
#include "mesh/vtk_pipeline_volume.h"
#endif

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace mv;

// The fastest of a few runs: the machine may be busy, and the minimum is the least disturbed.
template <typename Fn>
auto fastestOf(int runs, Fn&& fn)
{
    auto best = fn();
    for (int i = 1; i < runs; ++i) {
        auto r = fn();
        if (r.seconds < best.seconds)
            best = r;
    }
    return best;
}

struct Reference {
    double volume;
    const char* how;
};

Reference referenceVolume(const Scene& scene, const Field& field)
{
    // One ball, or balls that all share a centre, is a sphere with NOTES.md's radius.
    bool shared = true;
    double q = 0, radius = field.balls()[0].radius;
    for (const Ball& b : field.balls()) {
        shared = shared && b.center == field.balls()[0].center && b.radius == radius;
        q += b.density;
    }
    if (shared)
        return {test::singleBallVolume(field.kernel(), radius, q, scene.threshold), "exact sphere"};
    ErrorControlOptions c;
    c.relError = 2e-7;
    c.maxDepth = 12;
    const ControlledVolume v = refineToRelativeError(field, SubdivisionOptions{}, c);
    return {v.volume, "subdivision at 2e-7"};
}

double relative(double v, double ref)
{
    return ref != 0 ? std::fabs(v - ref) / ref : std::fabs(v);
}

void benchScene(const std::string& file, double target)
{
    const Scene scene = test::loadData(file);
    const Field field = test::fieldOf(scene);
    const Reference ref = referenceVolume(scene, field);
    std::printf("\n### %s (%zu balls, %s; reference %.10g, %s)\n\n", file.c_str(), scene.balls.size(),
                scene.kernel.c_str(), ref.volume, ref.how);

    ErrorControlOptions c;
    c.relError = target;
    ControlledVolume controlled = refineToRelativeError(field, SubdivisionOptions{}, c);
    for (int run = 0; run < 2; ++run) {
        const ControlledVolume again = refineToRelativeError(field, SubdivisionOptions{}, c);
        if (again.result.seconds < controlled.result.seconds) // seconds: the total over the depths run
            controlled = again;
    }
    const double achieved = std::max(relative(controlled.volume, ref.volume), 1e-12);
    std::printf("--rel-error %g: depth %d, volume %.10g (%s), true error %.2e, estimated %.2e, %llu cells, %.4f s\n\n",
                target, controlled.result.depth, controlled.volume, controlled.extrapolated ? "extrapolated" : "plain",
                achieved, controlled.estimatedError / controlled.volume,
                (unsigned long long)controlled.result.cells.visited, controlled.result.seconds);

    std::printf("| criterion | leaf | depth | estimate | lower | upper | true error | cells visited | evaluations | s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    const int depth = controlled.result.depth;
    for (Criterion cr : {Criterion::Tight, Criterion::Interval, Criterion::Range}) {
        for (LeafRule leaf : {LeafRule::Quadratic, LeafRule::Linear, LeafRule::Half}) {
            SubdivisionOptions o;
            o.depth = depth;
            o.criterion = cr;
            o.leaf = leaf;
            o.cellBudget = 200'000'000;
            if (predictVisitedCells(field, o) > 1e8) {
                std::printf("| %s | %s | %d | (skipped: over 1e8 cells) | | | | | | |\n", toString(cr), toString(leaf), depth);
                continue;
            }
            const VolumeResult r = fastestOf(cr == Criterion::Tight ? 3 : 1, [&] { return subdivisionVolume(field, o); });
            std::printf("| %s | %s | %d | %.10g | %.8g | %.8g | %.2e | %llu | %llu | %.4f |\n", toString(cr), toString(leaf),
                        depth, r.volume, r.lower, r.upper, relative(r.volume, ref.volume),
                        (unsigned long long)r.cells.visited, (unsigned long long)r.evaluations, r.seconds);
        }
    }

    // The baselines must meet the same requirement: a true error at most the target (the subdivision's own
    // is usually far smaller, since its estimate is conservative).
    const double equal = std::max(achieved, target);
    std::printf("\nuniform sampling (cell centres with F > 0) until its true error is at most %.2e:\n", equal);
    UniformSamplingResult u;
    bool reached = false;
    for (int n : {32, 64, 128, 192, 256, 384, 512, 768, 1024}) {
        UniformSamplingOptions uo;
        uo.resolution = n;
        uo.sampleBudget = 600'000'000;
        try {
            u = uniformSamplingVolume(field, uo);
        } catch (const std::exception&) {
            break;
        }
        const double e = relative(u.volume, ref.volume);
        std::printf("  resolution %4d: error %.2e, %llu evaluations, %.3f s\n", n, e, (unsigned long long)u.evaluations,
                    u.seconds);
        if (e <= equal) {
            reached = true;
            break;
        }
    }
    std::printf("  -> %s; evaluations ratio uniform / subdivision %s %.0fx\n", reached ? "reached" : "NOT reached within the budget",
                reached ? "=" : ">=", double(u.evaluations) / double(controlled.result.evaluations));

#ifdef METAVOL_WITH_MESH
    std::printf("VTK pipeline (vtkSampleFunction + vtkFlyingEdges3D + vtkMassProperties) until its true error is at most %.2e:\n", equal);
    VtkPipelineVolume p;
    reached = false;
    for (int n : {64, 128, 192, 256, 384, 512}) {
        try {
            p = vtkPipelineVolume(field, n);
        } catch (const std::exception& e) {
            std::printf("  resolution %d: %s\n", n, e.what());
            break;
        }
        const double e = relative(p.volume, ref.volume);
        std::printf("  resolution %4d: error %.2e, %.3f s\n", n, e, p.seconds);
        if (e <= equal) {
            reached = true;
            break;
        }
    }
    std::printf("  -> %s; time ratio VTK / subdivision %s %.1fx\n", reached ? "reached" : "NOT reached up to 512^3",
                reached ? "=" : ">=", p.seconds / controlled.result.seconds);
#endif
}

} // namespace

int main(int argc, char** argv)
{
    const double target = argc > 1 ? std::atof(argv[1]) : 1e-4;
    if (!(target > 0)) {
        std::fprintf(stderr, "usage: metavol_volume_bench [relative error > 0, default 1e-4] [scene.json ...]\n");
        return 2;
    }
    std::printf("# metavol_volume_bench: subdivision volume (paper Sect. 3) at relative error %g, %d threads\n", target,
                int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
    std::vector<std::string> files(argv + std::min(argc, 2), argv + argc);
    if (files.empty())
        files = {"sphere-murakami.json", "fig3-five-balls.json", "ten-balls-one-point.json", "sheet-38.json",
                 "blob-1000.json"};
    for (const std::string& file : files)
        benchScene(file, target);
    return 0;
}
