// metavol_volume_bench: the subdivision volume's benchmark table (not run by ctest). For each scene: error
// control at the target, certified error control at 1e-2, 1e-3 and 1e-4, the certified bounds' width at the
// default depth against the paper's cell enclosure, then each criterion and leaf rule at the depth error control
// reached. Beside them, uniform sampling and the VTK pipeline (vtkSampleFunction + vtkFlyingEdges3D +
// vtkMassProperties) at equal error. True errors are against the independent ray oracle (tests/oracle).
// Usage: metavol_volume_bench [relative error, default 1e-4] [scene file in data/ ...; default: five scenes]
#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "test_support.h"

#include "bench/baselines/uniform_sampling.h"
#include "field/kernel.h"
#include "volume/error_control.h"
#include "volume/octree_volume.h"
#ifdef METAVOL_WITH_MESH
#include "bench/baselines/vtk_pipeline_volume.h"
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

template <typename T>
struct Timed {
    T value;
    double seconds;
};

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

// The ray oracle's volume to 1e-8; NaN for scenes over 100 balls, on which the oracle does not converge in
// reasonable time (its rays meet too many silhouettes). Those get times and bounds only.
double referenceVolume(const Scene& scene)
{
    if (scene.balls.size() > 100)
        return NAN;
    return oracle::referenceVolume(oracle::oracleScene(scene), scene.name);
}

double relative(double v, double ref)
{
    return ref != 0 ? std::fabs(v - ref) / ref : std::fabs(v);
}

// The tightest certified run's bounds: a stand-in reference where the oracle has none.
struct CertifiedReference {
    double midpoint = NAN;
    double halfWidth = NAN; // relative to the midpoint: the stand-in's own error is at most this
};

// Certified error control: the depth, time and evaluations that prove each relative width.
CertifiedReference benchCertified(const Field& field, double reference)
{
    CertifiedReference tightest;
    std::printf("| --certified | depth | lower | upper | half width / lower | holds | evaluations | s "
                "|\n|---|---|---|---|---|---|---|---|\n");
    for (double target : {1e-2, 1e-3, 1e-4}) {
        ErrorControlOptions c;
        c.relError = target;
        c.certified = true;
        const ControlledVolume v = fastestOf(2, [&] {
                                       ControlledVolume r = refineToRelativeError(field, SubdivisionOptions{}, c);
                                       return Timed<ControlledVolume>{r, r.result.seconds};
                                   }).value;
        const DepthEstimate& e = v.estimate;
        std::printf("| %.0e | %d | %.10g | %.10g | %.2e | %s | %llu | %.4f |\n", target, v.result.depth, e.lower,
                    e.upper, 0.5 * (e.upper - e.lower) / e.lower,
                    std::isnan(reference)                          ? "(no reference)"
                    : e.lower <= reference && reference <= e.upper ? "yes"
                                                                   : "NO",
                    (unsigned long long)v.result.evaluations, v.result.seconds);
        tightest.midpoint = 0.5 * (e.lower + e.upper);
        tightest.halfWidth = 0.5 * (e.upper - e.lower) / tightest.midpoint;
    }
    return tightest;
}

#ifdef METAVOL_WITH_MESH
// Without an oracle reference, the VTK pipeline at 384^3 against the certified midpoint, and error control
// asked for the error VTK reached there: the same error, both ways measured against the same stand-in.
void benchVtkAtItsOwnError(const Field& field, const CertifiedReference& stand, double controlledSeconds, double target)
{
    constexpr int kResolution = 384;
    const VtkPipelineVolume p = vtkPipelineVolume(field, kResolution);
    const double vtkError = relative(p.volume, stand.midpoint);
    std::printf("\nVTK pipeline at %d^3: volume %.10g, %.3f s; against the certified midpoint %.10g (itself within "
                "%.1e): error %.2e\n",
                kResolution, p.volume, p.seconds, stand.midpoint, stand.halfWidth, vtkError);
    std::printf("  time ratio VTK at %d^3 / --rel-error %g = %.1fx\n", kResolution, target,
                p.seconds / controlledSeconds);
    ErrorControlOptions c;
    c.relError = std::max(vtkError, target);
    const ControlledVolume atVtk = fastestOf(3, [&] {
                                       ControlledVolume r = refineToRelativeError(field, SubdivisionOptions{}, c);
                                       return Timed<ControlledVolume>{r, r.result.seconds};
                                   }).value;
    std::printf("  --rel-error %.2e (VTK's error): volume %.10g, against the midpoint %.2e, %.4f s; time ratio "
                "VTK / subdivision = %.1fx\n",
                c.relError, atVtk.estimate.volume, relative(atVtk.estimate.volume, stand.midpoint),
                atVtk.result.seconds, p.seconds / atVtk.result.seconds);
}
#endif

// The certified bounds against the paper's enclosure (inside cells; inside plus undetermined) at the default
// depth: as every run reports them, and with wide cells split as --certified does.
void benchWidth(const Field& field)
{
    for (const bool split : {false, true}) {
        SubdivisionOptions o;
        o.placement = generalPlacement(0);
        const VolumeResult r = split ? test::splitAsCertified(field, o) : subdivisionVolume(field, o);
        std::printf("%sat the default depth %d%s: certified width %.4g, the paper's enclosure %.4g, %.0fx narrower, "
                    "%.3f s\n%s",
                    split ? "" : "\n", r.depth, split ? ", cells split as --certified 1e-3 does" : "",
                    r.upper - r.lower, r.cellsUpper - r.cellsLower, (r.cellsUpper - r.cellsLower) / (r.upper - r.lower),
                    r.seconds, split ? "\n" : "");
    }
}

void benchScene(const std::string& file, double target)
{
    const Scene scene = test::loadData(file);
    const Field field = test::fieldOf(scene);
    const double reference = referenceVolume(scene);
    std::printf("\n### %s (%zu balls, %s; ray oracle %.12g)\n\n", file.c_str(), scene.balls.size(),
                scene.kernel.c_str(), reference);

    ErrorControlOptions c;
    c.relError = target;
    const ControlledVolume controlled =
        fastestOf(3, [&] {
            ControlledVolume r = refineToRelativeError(field, SubdivisionOptions{}, c);
            return Timed<ControlledVolume>{r, r.result.seconds}; // seconds: the total over every pass
        }).value;
    const double achieved = std::max(relative(controlled.estimate.volume, reference), 1e-12);
    std::printf("--rel-error %g: depth %d, volume %.10g, true error %.2e, estimated %.2e, %d passes, %llu evaluations, "
                "%.4f s\n\n",
                target, controlled.result.depth, controlled.estimate.volume, achieved,
                controlled.estimate.estimatedError / controlled.estimate.volume, controlled.passes,
                (unsigned long long)controlled.result.evaluations, controlled.result.seconds);
    const CertifiedReference stand = benchCertified(field, reference);
    benchWidth(field);

    std::printf(
        "| criterion | leaf | depth | estimate | lower | upper | true error | cells visited | evaluations | s |\n");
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
                std::printf("| %s | %s | %d | (skipped: over 1e8 cells) | | | | | | |\n", toString(cr), toString(leaf),
                            depth);
                continue;
            }
            const VolumeResult r =
                fastestOf(cr == Criterion::Tight ? 3 : 1, [&] { return subdivisionVolume(field, o); });
            std::printf("| %s | %s | %d | %.10g | %.8g | %.8g | %.2e | %llu | %llu | %.4f |\n", toString(cr),
                        toString(leaf), depth, r.volume, r.lower, r.upper, relative(r.volume, reference),
                        (unsigned long long)r.cells.visited, (unsigned long long)r.evaluations, r.seconds);
        }
    }

    if (std::isnan(reference)) {
        std::printf("\n(no independent reference for this scene: uniform sampling is not compared; the VTK pipeline "
                    "is, against the tightest certified run's midpoint)\n");
#ifdef METAVOL_WITH_MESH
        benchVtkAtItsOwnError(field, stand, controlled.result.seconds, target);
#endif
        return;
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
        const double e = relative(u.volume, reference);
        std::printf("  resolution %4d: error %.2e, %llu evaluations, %.3f s\n", n, e, (unsigned long long)u.evaluations,
                    u.seconds);
        if (e <= equal) {
            reached = true;
            break;
        }
    }
    std::printf("  -> %s; evaluations ratio uniform / subdivision %s %.0fx\n",
                reached ? "reached" : "NOT reached within the budget",
                reached ? "=" : ">=", double(u.evaluations) / double(controlled.result.evaluations));

#ifdef METAVOL_WITH_MESH
    std::printf("VTK pipeline (vtkSampleFunction + vtkFlyingEdges3D + vtkMassProperties) until its true error is at "
                "most %.2e:\n",
                equal);
    VtkPipelineVolume p;
    reached = false;
    for (int n : {64, 128, 192, 256, 384, 512}) {
        try {
            p = vtkPipelineVolume(field, n);
        } catch (const std::exception& e) {
            std::printf("  resolution %d: %s\n", n, e.what());
            break;
        }
        const double e = relative(p.volume, reference);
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
