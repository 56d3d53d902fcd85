#pragma once
// Named scenes for the accuracy benchmarks and tests: the bundled ones, and scenes chosen to be hard for a
// lattice (sheets and grids whose centres lie on cell faces, tilted and translated copies, copies aligned
// with MetaVol's own lattices), lines, clusters, every kernel, from 1 to 100,000 balls.
#include "scene/scene.h"

#include <string>
#include <vector>

namespace mv::test {

struct FamilyScene {
    std::string name;
    std::string kernel;
    double threshold = 0;
    std::vector<Ball> balls;
    // The oracle's volume is that of `reference` times `copies`: a scene of many far-apart rotated copies
    // of one cluster is measured through the cluster alone (rotation and translation keep volume).
    std::vector<Ball> reference;
    double copies = 1;
    // The oracle's tolerance for the reference: kReferenceTolerance, coarser where the oracle would take an
    // hour (turned sheets, grids, clusters); targets below a hundred times it are not compared.
    double referenceTolerance = 1e-8;
    double smallestTarget = 1e-6; // the benchmark's targets go down to this
};

// Every scene of the family, in a fixed order. large = false leaves out those over 2,000 balls.
std::vector<FamilyScene> sceneFamily(bool large);

// The hexagonal sheet of the accuracy issue: 38 Murakami balls on z = 0 at spacing 0.9 in rows of 4, 5, 6,
// 7, 6, 6, 4 (the row of 7 on the x axis, centred on the origin); R = 1, q = 1, T0 = 0.3.
std::vector<Ball> hexagonalSheet();

// blob-1000 with every 100th ball drifting 0.15 per frame along x: a few moving balls in one large set.
Scene movingBlob(int frames);
// cloud-10k with every 100th ball drifting the same way: 100 moving balls among 10,000.
Scene movingCloud(int frames);

// The accuracy issue's pinch-off scene: a sheet of columns x rows Murakami balls on z = 0 at spacing 0.9,
// R = 1, q = 1, T0 = 0.3, from which the given balls (index = column * rows + row) fall 4.5 units along -z
// over 30 frames and pinch off.
Scene fallingSheet(int columns, int rows, const std::vector<int>& falling);
// Its indices: the first `count` balls of column c, and the whole row r.
std::vector<int> sheetColumn(int rows, int column, int count);
std::vector<int> sheetRow(int columns, int rows, int row);

// The balls rotated by the rotation with these Euler angles (z, then y, then x) about the origin, then moved.
std::vector<Ball> transformed(std::vector<Ball> balls, double az, double ay, double ax,
                              const Vec3& move = Vec3::Zero());

} // namespace mv::test
