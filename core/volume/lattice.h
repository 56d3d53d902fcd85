#pragma once
#include "field/box.h"
#include "scene/scene.h"

#include <Eigen/Core>

#include <vector>

namespace mv {

// Where a subdivision's cells lie in space. The paper's pictures use an axis-aligned octree; MetaVol
// measures on generic lattices instead. Scenes are mostly built on axis-aligned grids and planes, and a
// lattice aligned with a flat face cuts it at the same height in every cell, so the cells' errors add up
// instead of cancelling: a flat sheet is an order of magnitude less accurate at one depth on an aligned
// lattice than on a tilted one, and its error there changes sign with the lattice's offset, so that
// successive depths cannot estimate it (docs/method.md, "Lattices").
struct LatticePlacement {
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity(); // the lattice's axes in scene coordinates (columns)
    Vec3 shift = Vec3::Zero(); // in [0, 1)^3: the root's offset within its margin, or the lattice's in eps
    bool centred = false;      // the paper's root: the bounding cube of the influence spheres, no margin
    // eps lattices: the root's corner lies on the grid of 2^rootGrid eps, so that the cells rootGrid levels
    // above the finest lie on one grid of space whatever the balls' extent (a block cache's blocks).
    int rootGrid = 0;
};

// The axis-aligned root of the paper's pictures (Fig. 2, Sect. 3.2).
LatticePlacement paperPlacement();
// Fixed generic placements, k = 0, 1, ...: rotations about irrational axes by irrational angles, far from
// every symmetry of the cube and from each other, with irrational shifts. Deterministic.
LatticePlacement generalPlacement(int k);
constexpr int kGeneralPlacements = 4;

// The cube of one subdivision, in lattice coordinates: a point p of the scene is at
// axes^T (p - anchor) - rootLo, so the root is [0, rootEdge]^3 and a cell's corners are integer multiples
// of its edge. The anchor is a point of the scene (a ball's centre), so coordinates stay small wherever the
// scene lies; on an eps lattice it is the origin, so that the lattice is one fixed grid of space.
struct LatticeBasis {
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    Vec3 anchor = Vec3::Zero();
    Vec3 rootLo = Vec3::Zero();
    double rootEdge = 1;

    Vec3 toLocal(const Vec3& p) const { return axes.transpose() * (p - anchor) - rootLo; }
    Vec3 toScene(const Vec3& local) const { return anchor + axes * (local + rootLo); }
};

// edge rounded to 12 significant bits: with a root edge of that form, every cell corner i * edge / 2^depth
// (i < 2^41) is exact, so cells tile the root exactly and their volumes are exact powers.
double exactLatticeEdge(double edge);

// The fraction of the root's edge by which a general placement's root exceeds the scene's extent: room for
// the shift, so that every level's cells sit at an unrelated offset.
constexpr double kLatticeMargin = 1.0 / 16.0;

// The basis for a subdivision to the given depth (eps <= 0) or on the eps lattice (eps > 0, depth chosen
// so that the root holds the balls). Throws BudgetRefused when eps would need more than maxDepth levels.
LatticeBasis latticeBasis(const std::vector<Ball>& balls, const LatticePlacement& placement, double eps, int& depth,
                          int maxDepth);

// The balls in lattice coordinates (centres moved, capsules' axes and elements' frames turned; radius and
// density as they are).
std::vector<Ball> ballsInLattice(const std::vector<Ball>& balls, const LatticeBasis& basis);

} // namespace mv
