#pragma once
#include "field/field.h"
#include "volume/inclusion.h"
#include "volume/leaf_estimate.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace mv {

// Default ceiling on the cells one subdivision may visit: a few minutes of work on 2 cores.
constexpr uint64_t kDefaultCellBudget = 1'000'000'000;

struct SubdivisionOptions {
    int depth = 8;           // smallest cell = bounding cube / 2^depth (used when eps <= 0)
    double eps = 0;          // > 0: smallest cell edge in scene units, on a lattice aligned to eps * 2^k
    Criterion criterion = Criterion::Tight;
    LeafRule leaf = LeafRule::Quadratic;
    uint64_t cellBudget = kDefaultCellBudget; // visited cells; the job is refused or stopped past it
};

struct CellCounts {
    uint64_t inside = 0;       // cells certified inside (any level)
    uint64_t undetermined = 0; // finest-level cells the criterion could not decide
    uint64_t visited = 0;      // every cell looked at, the root included
};

struct VolumeResult {
    double volume = 0; // the estimate
    double lower = 0;  // inside cells: <= true volume
    double upper = 0;  // inside plus undetermined cells: >= true volume
    CellCounts cells;
    uint64_t evaluations = 0; // field evaluations: 2 per inclusion test (Sect. 3.2), 1 per linear leaf
    uint64_t ballTerms = 0;   // kernel terms summed in those evaluations
    int depth = 0;            // levels below the root
    double leafEdge = 0;      // edge of the finest cells
    Box root;                 // the subdivided cube
    double seconds = 0;
    // The estimates that runs at depth - 1 and depth - 2 over the same root would give (NaN above the root),
    // gathered in the same pass: successive depths for error control at ~10% extra work.
    double coarser[2] = {0, 0};
};

// The cube that is subdivided: the bounding cube of the influence spheres for a depth, or the
// eps-aligned cube that holds them. depthOut gets the number of levels.
Box subdivisionRoot(const Box& bounds, const SubdivisionOptions& options, int& depthOut);

// Volume of {F > 0} by recursive subdivision (Sect. 3), parallel over subtrees with TBB. The criterion
// only decides where subdivision may stop early; each finest cell is judged with the tight inclusion,
// so the three criteria give the same estimate at one depth and differ in work. The result is
// bit-identical for any thread count. Throws BudgetError when the job would pass options.cellBudget.
VolumeResult subdivisionVolume(const Field& field, const SubdivisionOptions& options);

// Cells visited at the requested depth, predicted from two shallow runs (for refusing up front).
double predictVisitedCells(const Field& field, const SubdivisionOptions& options);

// One cell as the subdivision saw it, for display and debugging.
struct OctreeCell {
    Box box;
    int level = 0;
    CellState state = CellState::Undetermined; // undetermined and level < depth: the cell was split
    bool split = false;
    Range enclosure;      // the criterion's [lb, ub] of F over the cell
    uint32_t balls = 0;   // balls kept (their influence sphere meets the cell)
    double fraction = 0;  // leaf estimate of a finest undetermined cell, else 0 or 1
};

struct OctreeRecord {
    std::vector<OctreeCell> cells; // depth-first order, parents before children
    VolumeResult result;
    bool truncated = false; // maxCells reached: the record stops there, the result is not filled
};

// The subdivision's cells, single-threaded; stops recording after maxCells.
OctreeRecord recordOctree(const Field& field, const SubdivisionOptions& options, size_t maxCells);

} // namespace mv
