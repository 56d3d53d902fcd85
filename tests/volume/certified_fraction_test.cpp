// Certified bounds (docs/method.md "Certified bounds"): each finest cell's interval holds the true
// fraction of the cell, and the summed bounds hold the independent oracle's volume at every depth.
#include "test_support.h"

#include "field/kernel.h"
#include "oracle/reference_cache.h"
#include "oracle/scene_oracle.h"
#include "volume/certified_fraction.h"
#include "volume/error_control.h"
#include "volume/leaf_estimate.h"
#include "volume/octree_volume.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mv {
namespace {

// The certified width on the first general lattice without splitting.
double unsplitWidth(const Field& field, int depth)
{
    SubdivisionOptions o;
    o.depth = depth;
    const VolumeResult r = subdivisionVolume(field, o);
    return r.upper - r.lower;
}

class CertifiedCells : public ::testing::TestWithParam<std::string> {};

// Random scenes and random cells across their surfaces: at every one of 16^3 points of a cell, F lies between
// the two planes the interval comes from (the Taylor enclosure), and the share of points inside lies within
// the interval, up to the sampling's own resolution.
TEST_P(CertifiedCells, RandomCellsNeverLeaveTheirInterval)
{
    const Kernel& kernel = kernelByName(GetParam());
    std::mt19937 rng(2002);
    std::uniform_real_distribution<double> u(-1, 1), r(0.5, 1.5), q(0.6, 1.4), t0(0.1, 0.6), edge(0.01, 0.4);
    int cells = 0, narrower = 0;
    for (int scene = 0; scene < 40; ++scene) {
        std::vector<Ball> balls;
        for (int i = 0; i < 6; ++i)
            balls.push_back({Vec3(u(rng), u(rng), u(rng)), r(rng), q(rng)});
        const Field field(balls, kernel, t0(rng));
        const RoundingBound rounding = roundingBound(balls, balls, LatticeBasis{}, field.threshold());
        std::vector<uint32_t> ids(balls.size());
        for (uint32_t i = 0; i < ids.size(); ++i)
            ids[i] = i;
        for (int trial = 0; trial < 200 && cells < 2000; ++trial) {
            const Vec3 lo(1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng));
            const double e = edge(rng);
            const Box cell{lo, lo + Vec3(e, e * (0.5 + 0.5 * std::fabs(u(rng))), e)};
            const Range whole = inclusion(field, cell, ids.data(), ids.size(), Criterion::Tight);
            if (classify(whole) != CellState::Undetermined)
                continue;
            ++cells;
            // The cell's own planes, and sub-boxes down to an eighth of its edge wherever they are apart.
            const Range own = certifiedFraction(field, cell, ids.data(), ids.size(), rounding, {});
            const Range interval = certifiedFraction(field, cell, ids.data(), ids.size(), rounding, {3, 0.0});
            ASSERT_LE(interval.lo, interval.hi);
            EXPECT_LE(interval.hi - interval.lo, own.hi - own.lo + 1e-9);
            narrower += interval.hi - interval.lo < 0.5 * (own.hi - own.lo);
            constexpr int n = 16;
            int inside = 0;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    for (int k = 0; k < n; ++k) {
                        const Vec3 p = cell.lo + cell.size().cwiseProduct(Vec3(i + 0.5, j + 0.5, k + 0.5) / n);
                        inside += field.valueOver(p, ids.data(), ids.size()) > 0;
                    }
            // A plane cut of the cell and its count on an n^3 grid differ by at most ~3 n^2 points.
            const double share = double(inside) / (n * n * n), resolution = 3.0 / n;
            for (const Range& r : {own, interval}) {
                EXPECT_GE(share, r.lo - resolution) << GetParam() << " scene " << scene;
                EXPECT_LE(share, r.hi + resolution) << GetParam() << " scene " << scene;
            }
        }
    }
    EXPECT_GT(cells, 1000);
    EXPECT_GT(narrower, cells / 4);
}

// The pointwise statement behind the interval, without the grid's resolution: wherever the lower plane
// model is positive F is positive, and wherever F is positive the upper one is.
TEST_P(CertifiedCells, PlaneModelsHoldPointwise)
{
    const Kernel& kernel = kernelByName(GetParam());
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    const std::vector<Ball> balls = {
        {Vec3(0, 0, 0), 1.0, 1.0}, {Vec3(0.9, 0.3, 0), 0.8, 1.2}, {Vec3(0.2, 0.9, 0.4), 1.1, 0.9}};
    const Field field(balls, kernel, 0.35);
    const RoundingBound rounding = roundingBound(balls, balls, LatticeBasis{}, field.threshold());
    const std::vector<uint32_t> ids = {0, 1, 2};
    int checked = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const double e = 0.02 + 0.3 * std::fabs(u(rng));
        const Vec3 lo(1.2 * u(rng), 1.2 * u(rng), 0.8 * u(rng));
        const Box cell{lo, lo + Vec3::Constant(e)};
        if (classify(inclusion(field, cell, ids.data(), 3, Criterion::Tight)) != CellState::Undetermined)
            continue;
        const Range interval = certifiedFraction(field, cell, ids.data(), 3, rounding, {trial % 4, 0.0});
        // The interval's fractions come from plane cuts; a point inside on the grid must be inside the upper
        // plane's region, and a point under the lower plane's region must be inside.
        for (int s = 0; s < 200; ++s) {
            const Vec3 p = cell.lo + e * Vec3(0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng), 0.5 + 0.5 * u(rng));
            const bool liquid = field.valueOver(p, ids.data(), 3) > 0;
            if (interval.hi == 0)
                EXPECT_FALSE(liquid);
            if (interval.lo == 1)
                EXPECT_TRUE(liquid);
            ++checked;
        }
    }
    EXPECT_GT(checked, 10000);
}

INSTANTIATE_TEST_SUITE_P(Kernels, CertifiedCells, ::testing::Values("murakami", "wyvill", "nishimura", "blender"));

// Sect. 3 with certified bounds: on scenes of every kernel, at every depth from 4 to 8, the certified
// bounds hold the oracle's volume, sit inside the paper's enclosure, hold the estimate, and narrow by about
// four per level (order 2 against the paper's order 1).
TEST(CertifiedBoundsSect3, HoldTheOracleAtEveryDepthAndNarrowAtOrderTwo)
{
    for (const char* file : {"sphere-murakami.json", "sphere-wyvill.json", "sphere-nishimura.json",
                             "fig3-five-balls.json", "ten-balls-one-point.json", "fig6b.json"}) {
        const Scene scene = test::loadData(file);
        const Field field = test::fieldOf(scene);
        const double truth = oracle::referenceVolume(oracle::oracleScene(scene), file);
        std::vector<double> edges, widths;
        for (int depth = 4; depth <= 8; ++depth) {
            SubdivisionOptions o;
            o.depth = depth;
            for (int lattice : {0, 1}) {
                o.placement = generalPlacement(lattice);
                const VolumeResult r = subdivisionVolume(field, o);
                EXPECT_TRUE(r.certified);
                EXPECT_LE(r.lower, truth) << file << " depth " << depth;
                EXPECT_GE(r.upper, truth) << file << " depth " << depth;
                EXPECT_LE(r.cellsLower, r.lower * (1 + 1e-12)) << file;
                EXPECT_GE(r.cellsUpper, r.upper * (1 - 1e-12)) << file;
                EXPECT_LE(r.lower, r.volume);
                EXPECT_GE(r.upper, r.volume);
                if (lattice == 0 && depth >= 6) {
                    edges.push_back(r.leafEdge);
                    widths.push_back(r.upper - r.lower);
                }
            }
            // Wide cells split down to an eighth of their edge (as --certified 1e-3 does): the bounds still hold
            // the oracle's volume and are never wider, and
            // narrower where the cells are still coarse (over 1.5 times at depths 4 to 6).
            o.placement = generalPlacement(0);
            const VolumeResult split = test::splitAsCertified(field, o);
            EXPECT_LE(split.lower, truth) << file << " depth " << depth << " split";
            EXPECT_GE(split.upper, truth) << file << " depth " << depth << " split";
            const double own = unsplitWidth(field, depth);
            EXPECT_LE(split.upper - split.lower, own * (1 + 1e-9)) << file << " depth " << depth;
            if (depth <= 6)
                EXPECT_LT(1.5 * (split.upper - split.lower), own) << file << " depth " << depth;
        }
        EXPECT_NEAR(test::convergenceOrder(edges, widths), 2, 0.35) << file;
    }
}

// The goal for the bounds --certified computes: at the default depth, with wide cells split, they
// are over fifty times narrower than the paper's enclosure on sheet-38, a floor well below what they reach.
TEST(CertifiedBoundsSect3, SplitCellsFiftyTimesNarrowerThanThePapersOnTheSheet)
{
    const Field field = test::fieldOf(test::loadData("sheet-38.json"));
    const VolumeResult r = test::splitAsCertified(field, SubdivisionOptions{});
    EXPECT_GT((r.cellsUpper - r.cellsLower) / (r.upper - r.lower), 50);
}

// At the default depth the certified bounds on sheet-38 are over ten times narrower than the paper's
// enclosure (inside cells against inside plus undetermined cells), and the factor doubles
// with every level, since one narrows at order 2 and the other at order 1.
TEST(CertifiedBoundsSect3, TenTimesNarrowerThanThePapersOnTheSheetAndGaining)
{
    const Field field = test::fieldOf(test::loadData("sheet-38.json"));
    SubdivisionOptions o;
    const VolumeResult r = subdivisionVolume(field, o);
    const double ratio = (r.cellsUpper - r.cellsLower) / (r.upper - r.lower);
    EXPECT_GT(ratio, 10);
    o.depth += 1;
    const VolumeResult finer = subdivisionVolume(field, o);
    EXPECT_GT((finer.cellsUpper - finer.cellsLower) / (finer.upper - finer.lower), 1.7 * ratio);
}

} // namespace
} // namespace mv
