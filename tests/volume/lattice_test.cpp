// Sect. 3's subdivision on generic lattices (docs/method.md, "Lattices"): placements, exact cell corners,
// lattice coordinates that keep far-away scenes exact, and the eps lattice as one fixed grid of space.
#include "test_support.h"

#include "field/kernel.h"
#include "volume/lattice.h"
#include "volume/octree_volume.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace mv {
namespace {

// The 24 rotations that map the cube's lattice onto itself.
std::vector<Eigen::Matrix3d> cubeSymmetries()
{
    std::vector<Eigen::Matrix3d> out;
    const std::array<std::array<int, 3>, 6> perms = {
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (const auto& p : perms)
        for (int signs = 0; signs < 8; ++signs) {
            Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
            for (int i = 0; i < 3; ++i)
                m(i, p[size_t(i)]) = (signs >> i) & 1 ? -1 : 1;
            if (m.determinant() > 0)
                out.push_back(m);
        }
    return out;
}

double degreesFromSymmetry(const Eigen::Matrix3d& r)
{
    double best = 180;
    for (const Eigen::Matrix3d& s : cubeSymmetries())
        best = std::min(best, Eigen::AngleAxisd(r * s.transpose()).angle() * 180 / M_PI);
    return best;
}

TEST(LatticePlacement, GeneralPlacementsAreFarFromTheCubesSymmetriesAndFromEachOther)
{
    EXPECT_EQ(cubeSymmetries().size(), 24u);
    for (int k = 0; k < kGeneralPlacements; ++k) {
        const LatticePlacement p = generalPlacement(k);
        EXPECT_NEAR((p.axes.transpose() * p.axes - Eigen::Matrix3d::Identity()).norm(), 0, 1e-14);
        EXPECT_GT(degreesFromSymmetry(p.axes), 36) << k;
        EXPECT_TRUE((p.shift.array() >= 0).all() && (p.shift.array() < 1).all());
        for (int j = 0; j < k; ++j)
            EXPECT_GT(degreesFromSymmetry(p.axes * generalPlacement(j).axes.transpose()), 31) << j << " " << k;
    }
    EXPECT_EQ(paperPlacement().axes, Eigen::Matrix3d::Identity());
}

TEST(LatticePlacement, RootEdgesMakeEveryCornerExact)
{
    for (double edge : {1.0, 7.4, 0.0123, 3e5, 1.0 / 3.0}) {
        const double e = exactLatticeEdge(edge);
        EXPECT_GE(e, edge);
        EXPECT_LE(e, edge * (1 + 1.0 / 2048));
        // i * e / 2^40 is exact for every i < 2^41: the product of a 12-bit and a 41-bit integer.
        const double leaf = std::ldexp(e, -40);
        const int64_t i = (int64_t(1) << 41) - 12345;
        EXPECT_EQ(double(i) * leaf - double(i - 1) * leaf, leaf);
    }
}

TEST(LatticePlacement, FrameMapsThereAndBack)
{
    const std::vector<Ball> balls = test::loadData("fig3-five-balls.json").balls;
    int depth = 6;
    const LatticeBasis basis = latticeBasis(balls, generalPlacement(1), 0, depth, kMaxDepth);
    for (const Ball& b : balls) {
        const Vec3 local = basis.toLocal(b.center);
        EXPECT_NEAR((basis.toScene(local) - b.center).norm(), 0, 1e-12);
        // Every influence sphere lies inside the root [0, edge]^3.
        EXPECT_TRUE((local.array() - b.radius >= 0).all() && (local.array() + b.radius <= basis.rootEdge).all());
    }
}

// Lattice coordinates are relative to a ball of the scene: a scene a long way from the origin loses nothing
// (absolute coordinates would round a unit ball at x = 1e16 to the bounds [0, 0]).
TEST(LatticePlacement, AFarAwaySceneHasItsVolume)
{
    const Kernel& k = kernelByName("murakami");
    const double exact = test::singleBallVolume(k, 1, 1, 0.5);
    for (double x : {0.0, 1e6, 1e12, 1e16}) {
        SubdivisionOptions o;
        o.depth = 7;
        const VolumeResult r = subdivisionVolume(Field({Ball{Vec3(x, -3 * x, 0.5), 1, 1}}, k, 0.5), o);
        EXPECT_LE(r.lower, exact) << x;
        EXPECT_GE(r.upper, exact) << x;
        EXPECT_NEAR(r.volume, exact, 1e-6 * exact) << x;
    }
}

// The eps lattice is one grid of space: another ball far away leaves the cells of the first as they were,
// and a move by whole lattice steps along the lattice's axes reproduces the volume.
TEST(LatticePlacement, EpsLatticeIsOneGridOfSpace)
{
    const Kernel& k = kernelByName("murakami");
    std::vector<Ball> balls = {Ball{Vec3(0.1, 0.2, 0.3), 1.0, 1.0}};
    SubdivisionOptions o;
    o.eps = 1.0 / 64;
    const VolumeResult alone = subdivisionVolume(Field(balls, k, 0.25), o);
    balls.push_back(Ball{Vec3(9.25, -4.125, 2.0), 0.7, 1.0});
    const VolumeResult both = subdivisionVolume(Field(balls, k, 0.25), o);
    EXPECT_EQ(alone.leafEdge, both.leafEdge);
    // The two roots differ by whole cells: their corners lie on one grid.
    const Vec3 cells = (both.lattice.rootLo - alone.lattice.rootLo) / alone.leafEdge;
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(cells[a], std::round(cells[a]), 1e-9) << a;
    const double far = test::singleBallVolume(k, 0.7, 1.0, 0.25);
    EXPECT_NEAR(both.volume - alone.volume, far, 1e-4 * far);
    const Vec3 steps = o.placement.axes * Vec3(-1125, 577, -330) * both.leafEdge;
    for (Ball& b : balls)
        b.center += steps;
    const VolumeResult moved = subdivisionVolume(Field(balls, k, 0.25), o);
    EXPECT_NEAR(moved.volume, both.volume, 1e-12 * both.volume);
    EXPECT_EQ(moved.cells.visited, both.cells.visited);
}

} // namespace
} // namespace mv
