#pragma once
#include "field/field.h"
#include "volume/block_cache.h"
#include "volume/inclusion.h"
#include "volume/lattice.h"
#include "volume/leaf_estimate.h"

#include "work_meter.h"

#include <array>
#include <cstdint>
#include <vector>

namespace mv {

// Default ceiling on the cells one subdivision may visit: a few minutes of work on 2 cores.
constexpr uint64_t kDefaultCellBudget = 1'000'000'000;
// Cell indices stay exact in int64 and doubles down to this level.
constexpr int kMaxDepth = 40;
// The depth of a fixed run when none is given: finest cells of 1/256 of the root's edge.
constexpr int kDefaultDepth = 8;
// A block cache (SubdivisionOptions::blocks) keeps cells this many levels above the finest: 16^3 finest cells
// at most, small enough that a changed ball spoils few of them, large enough that a lookup is rare.
constexpr int kBlockLevels = BlockSums::kLevels - 1;
// Estimates at depth - 1 .. depth - kCoarseLevels come with every run (VolumeResult::coarser).
constexpr int kCoarseLevels = 3;

struct SubdivisionOptions {
    int depth = kDefaultDepth; // smallest cell = root edge / 2^depth (used when eps <= 0)
    double eps = 0;            // > 0: smallest cell edge in scene units, on one fixed lattice of space
    Criterion criterion = Criterion::Tight;
    LeafRule leaf = LeafRule::Quadratic;
    LatticePlacement placement = generalPlacement(0);
    bool certify = true;          // certified bounds for the finest undetermined cells (costs a Hessian enclosure)
    BoxRefinement refinement;     // how far the certified bounds split a wide finest cell
    bool successiveDepths = true; // also the estimates at depth - 1 .. depth - 3 (VolumeResult::coarser)
    uint64_t cellBudget = kDefaultCellBudget; // visited cells; the job is refused or stopped past it
    WorkMeter* meter = nullptr; // the job's kernel terms go here as they are summed; stops the pass when it
                                // says so (budget or stop request). nullptr: unmetered
    // Blocks of earlier passes to reuse (a few levels above the finest, whose balls and place are unchanged),
    // and to add this pass's to. Used only without certified bounds and coarser levels, whose sums it does
    // not keep; the estimate is the same bit for bit, while evaluations and terms count only the work done.
    BlockCache* blocks = nullptr;
};

struct CellCounts {
    uint64_t inside = 0;       // cells certified inside (any level)
    uint64_t undetermined = 0; // finest-level cells the criterion could not decide
    uint64_t visited = 0;      // every cell looked at, the root included
};

// Per level of the subdivision: what a view of the octree lists beside it.
struct LevelCounts {
    uint64_t visited = 0;
    uint64_t inside = 0;
    uint64_t undetermined = 0; // at the finest level: left undetermined; above it: split
};

struct VolumeResult {
    double volume = 0;     // the estimate: inside cells plus each finest undetermined cell's leaf fraction
    double lower = 0;      // a certified lower bound of the true volume (the paper's cellsLower when not certified)
    double upper = 0;      // a certified upper bound
    double cellsLower = 0; // the paper's enclosure (Sect. 3): the inside cells
    double cellsUpper = 0; // the inside plus the undetermined cells
    bool certified = false;
    CellCounts cells;
    std::vector<LevelCounts> levels; // index = level, 0 = the root
    uint64_t evaluations = 0;        // field evaluations: 2 per inclusion test (Sect. 3.2), 1 per linear leaf
    uint64_t ballTerms = 0;          // kernel terms summed in those evaluations
    int depth = 0;                   // levels below the root
    double leafEdge = 0;             // edge of the finest cells
    LatticeBasis lattice;            // where the cells lie
    double seconds = 0;
    // The estimates that runs at depth - 1, depth - 2, depth - 3 on the same lattice would give (NaN above
    // the root, or when not asked for), gathered in the same pass: successive depths for error control.
    std::array<double, kCoarseLevels> coarser{};
};

// Volume of {F > 0} by recursive subdivision (Sect. 3), parallel over subtrees with TBB, in the lattice
// coordinates of options.placement. The criterion only decides where subdivision may stop early; each
// finest cell is judged with the tight inclusion, so the three criteria give the same estimate at one
// depth and differ in work. The result is bit-identical for any thread count. Throws BudgetRefused when the
// job would pass options.cellBudget.
VolumeResult subdivisionVolume(const Field& field, const SubdivisionOptions& options);

// Cells visited and kernel terms summed at the requested depth, predicted from two shallow runs (for
// refusing up front); zeros when the pass is shallow enough to just run.
struct PredictedWork {
    double cells = 0;
    double terms = 0;
};
PredictedWork predictWork(const Field& field, const SubdivisionOptions& options);
double predictVisitedCells(const Field& field, const SubdivisionOptions& options);

// One cell as the subdivision saw it, for display and debugging. Its box is in lattice coordinates.
struct OctreeCell {
    Box box;
    int level = 0;
    CellState state = CellState::Undetermined; // undetermined and level < depth: the cell was split
    bool split = false;
    Range enclosure;       // the criterion's [lb, ub] of F over the cell
    uint32_t balls = 0;    // balls kept (their influence sphere meets the cell)
    double fraction = 0;   // leaf estimate of a finest undetermined cell, else 0 or 1
    Range certified{0, 0}; // a finest undetermined cell's certified fraction; [0, 0] or [1, 1] otherwise
};

struct OctreeRecord {
    std::vector<OctreeCell> cells; // depth-first order, parents before children
    VolumeResult result;
    bool truncated = false; // maxCells reached: the record stops there, the result is not filled
};

// The subdivision's cells, single-threaded; stops recording after maxCells.
OctreeRecord recordOctree(const Field& field, const SubdivisionOptions& options, size_t maxCells);

// The record's boxes moved from lattice to scene coordinates, and the root cube there. Only an axis-aligned
// placement (paperPlacement) maps boxes to boxes; other placements throw std::invalid_argument.
void moveToScene(OctreeRecord& record);
Box sceneRoot(const LatticeBasis& basis);

} // namespace mv
