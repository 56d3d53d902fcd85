#include "volume/subdivision.h"

#include "volume/subdivision_sums.h"

#include "error.h"
#include "volume/pod_stack.h"
#include "wall_clock.h"

#include <tbb/task_group.h>

#include <atomic>
#include <chrono>
#include <cmath>

namespace mv::detail {

namespace {

// Subtrees above this level run as separate tasks; below it a task recurses alone. 8^3 = 512 tasks
// keep two cores busy, and since the reduction tree is fixed the sum does not depend on scheduling.
constexpr int kSpawnLevels = 3;
// The certified bounds' last widening: the compensated sums and the per-level products round to a few eps.
constexpr double kSumRounding = 1e-13;

// A cell by the integer coordinates of its lower corner on the finest lattice, and its level.
struct CellKey {
    int64_t i = 0, j = 0, k = 0;
    int level = 0;
};

LatticeBasis basisFor(const Field& field, const SubdivisionOptions& options, int& depth)
{
    if (options.eps <= 0 && (options.depth < 0 || options.depth > kMaxDepth))
        throw InputError("depth " + std::to_string(options.depth) + " is out of range (0 to " +
                         std::to_string(kMaxDepth) + ")");
    depth = options.depth;
    return latticeBasis(field.balls(), options.placement, options.eps, depth, kMaxDepth);
}

class Subdivision {
    // For each ball of a parent and each axis, its squared distance to the lower and the upper half of the
    // parent: a child's distance is the sum of three of them, so culling for the eight children is one pass
    // over the parent's balls rather than eight box tests per ball.
    struct HalfDistances {
        double d[3][2];
    };

    // One task's stacks: the kept balls of the cells on the current path, and their half distances.
    struct Scratch {
        PodStack<uint32_t> ids;
        PodStack<HalfDistances> halves;
    };

public:
    Subdivision(const Field& field, const SubdivisionOptions& options, OctreeRecord* record, size_t maxCells)
        : options_(options), record_(record), maxCells_(maxCells), basis_(basisFor(field, options, depth_)),
          local_(ballsInLattice(field.balls(), basis_), field.kernel(), field.threshold()),
          rounding_(roundingBound(field.balls(), local_.balls(), basis_, field.threshold()))
    {
        if (record_)
            record_->result.lattice = basis_; // a truncated record still places its cells
        for (int level = 0; level <= kMaxDepth + 1; ++level) {
            edges_[level] = std::ldexp(basis_.rootEdge, -level);
            span_[level] = level <= depth_ ? int64_t(1) << (depth_ - level) : 0;
        }
        const bool cacheable = options_.blocks && !options_.certify && !options_.successiveDepths && !record_;
        blockLevel_ = cacheable ? std::max(kSpawnLevels, depth_ - kBlockLevels) : -1;
    }

    VolumeResult run()
    {
        const auto start = Clock::now();
        Scratch scratch;
        scratch.ids.resize(local_.balls().size());
        for (uint32_t i = 0; i < scratch.ids.size(); ++i)
            scratch.ids[i] = i;
        Sums sums;
        if (!scratch.ids.empty())
            visit(CellKey{}, scratch, 0, scratch.ids.size(), sums);
        reportTerms(sums);
        if (options_.meter)
            options_.meter->throwIfStopped();
        if (overBudget_.load())
            throw BudgetExhausted("the subdivision passed its budget of " + std::to_string(options_.cellBudget) +
                                  " cells at depth " + std::to_string(depth_) +
                                  "; use a smaller depth, a larger eps or a looser relative error");
        VolumeResult r = assemble(sums);
        r.seconds = secondsSince(start);
        return r;
    }

private:
    double cellVolume(int level) const { return edges_[level] * edges_[level] * edges_[level]; }

    // Volume of the inside cells at levels 0..last, summed from the exact per-level counts.
    double insideVolume(const Sums& sums, int last) const
    {
        long double v = 0;
        for (int l = 0; l <= last; ++l)
            v += (long double)sums.insideAt[size_t(l)] * (long double)cellVolume(l);
        return double(v);
    }

    VolumeResult assemble(const Sums& sums) const
    {
        VolumeResult r;
        const double leaf = cellVolume(depth_);
        const double inside = insideVolume(sums, depth_);
        r.cellsLower = inside;
        r.cellsUpper = inside + double(sums.undetermined) * leaf;
        r.volume = inside + sums.fraction.value() * leaf;
        r.certified = options_.certify;
        if (r.certified) {
            r.lower = (inside + sums.certifiedLow.value() * leaf) * (1 - kSumRounding);
            r.upper = (inside + sums.certifiedHigh.value() * leaf) * (1 + kSumRounding);
        } else {
            r.lower = r.cellsLower;
            r.upper = r.cellsUpper;
        }
        for (int k = 1; k <= kCoarseLevels; ++k) {
            // No estimate above the root: depth k - 1 or less (and an empty scene, whose depth is 0) has none.
            if (depth_ < k || !options_.successiveDepths) {
                r.coarser[size_t(k - 1)] = NAN;
                continue;
            }
            r.coarser[size_t(k - 1)] = insideVolume(sums, depth_ - k) +
                                       (sums.coarseInside[k] + sums.coarseFraction[k]) * cellVolume(depth_ - k);
        }
        r.cells.inside = 0;
        for (int l = 0; l <= depth_; ++l) {
            r.cells.inside += sums.insideAt[size_t(l)];
            r.levels.push_back({sums.visitedAt[size_t(l)], sums.insideAt[size_t(l)],
                                l == depth_ ? sums.undetermined : sums.splitAt[size_t(l)]});
        }
        r.cells.undetermined = sums.undetermined;
        r.cells.visited = sums.visited;
        r.evaluations = sums.evaluations;
        r.ballTerms = sums.ballTerms;
        r.depth = depth_;
        r.leafEdge = edges_[depth_];
        r.lattice = basis_;
        return r;
    }

    Box boxOf(const CellKey& key) const
    {
        // Exact: the root edge has a 12-bit mantissa (exactLatticeEdge), so i * e is exact for i < 2^41.
        const double e = edges_[depth_];
        const int64_t n = span_[key.level];
        return Box{Vec3(double(key.i) * e, double(key.j) * e, double(key.k) * e),
                   Vec3(double(key.i + n) * e, double(key.j + n) * e, double(key.k + n) * e)};
    }

    CellKey child(const CellKey& key, int c) const
    {
        const int64_t h = span_[key.level + 1];
        return {key.i + h * (c & 1), key.j + h * ((c >> 1) & 1), key.k + h * ((c >> 2) & 1), key.level + 1};
    }

    // Appends to out the balls of ids[begin, end) whose culling sphere (the influence sphere, or for a capsule
    // the sphere about its centre that holds its region) meets the box.
    void keepMeeting(const Box& box, const PodStack<uint32_t>& ids, size_t begin, size_t end,
                     PodStack<uint32_t>& out) const
    {
        const BallArrays& a = local_.arrays();
        for (size_t k = begin; k < end; ++k) {
            const uint32_t i = ids[k];
            if (squaredDistance(box, Vec3(a.x[i], a.y[i], a.z[i])) < a.reachSq[i])
                out.push_back(i);
        }
    }

    // Appends one HalfDistances per ball of ids[begin, end) to out. The midplanes are the children's own
    // faces, so the culling agrees bit for bit with a box test against each child.
    void halfDistances(const CellKey& key, const PodStack<uint32_t>& ids, size_t begin, size_t end,
                       PodStack<HalfDistances>& out) const
    {
        const BallArrays& a = local_.arrays();
        const Box parent = boxOf(key);
        const Vec3 mid = boxOf(child(key, 0)).hi;
        const size_t base = out.size();
        out.resize(base + (end - begin));
        for (size_t k = begin; k < end; ++k) {
            const uint32_t i = ids[k];
            const double c[3] = {a.x[i], a.y[i], a.z[i]};
            HalfDistances& h = out[base + (k - begin)];
            for (int axis = 0; axis < 3; ++axis) {
                const double lo = parent.lo[axis], m = mid[axis], hi = parent.hi[axis], x = c[axis];
                const double dLow = x < lo ? lo - x : (x > m ? x - m : 0.0);
                const double dHigh = x < m ? m - x : (x > hi ? x - hi : 0.0);
                h.d[axis][0] = dLow * dLow;
                h.d[axis][1] = dHigh * dHigh;
            }
        }
    }

    // Hands the terms summed since the last report to the job's meter, which may stop the pass.
    void reportTerms(Sums& sums)
    {
        if (options_.meter && !options_.meter->add(sums.ballTerms - sums.reportedTerms))
            overBudget_.store(true);
        sums.reportedTerms = sums.ballTerms;
    }

    bool countVisit(Sums& sums, int level)
    {
        // A few milliseconds of work between reports: often enough to stop promptly, rare enough to cost nothing.
        constexpr uint64_t kReportTerms = 1u << 21;
        if (sums.ballTerms - sums.reportedTerms >= kReportTerms)
            reportTerms(sums);
        ++sums.visited;
        ++sums.visitedAt[size_t(level)];
        if ((sums.visited & 1023u) == 0) {
            if (visitedShared_.fetch_add(1024, std::memory_order_relaxed) + 1024 > options_.cellBudget)
                overBudget_.store(true);
        }
        return !overBudget_.load(std::memory_order_relaxed);
    }

    void countInclusion(Sums& sums, size_t count) const
    {
        if (options_.criterion != Criterion::Range && count > 0) {
            sums.evaluations += 2;
            sums.ballTerms += 2 * count;
        }
    }

    void addLeaf(const LeafEstimate& leaf, size_t count, Sums& sums) const
    {
        ++sums.undetermined;
        sums.fraction.add(leaf.fraction);
        sums.certifiedLow.add(leaf.certified.lo);
        sums.certifiedHigh.add(leaf.certified.hi);
        if (options_.leaf != LeafRule::Half || options_.certify) {
            ++sums.evaluations;
            sums.ballTerms += count;
        }
        if (leaf.certifiedBoxes > 1) { // the split boxes' own evaluations
            sums.evaluations += leaf.certifiedBoxes - 1;
            sums.ballTerms += uint64_t(leaf.certifiedBoxes - 1) * count;
        }
    }

    LeafEstimate leafOf(const Box& box, const uint32_t* ids, size_t count) const
    {
        return evaluateLeaf(local_, box, ids, count, options_.leaf, options_.certify ? &rounding_ : nullptr,
                            options_.refinement);
    }

    void visit(const CellKey& key, Scratch& scratch, size_t begin, size_t end, Sums& sums)
    {
        if (key.level == blockLevel_)
            visitBlock(key, scratch, begin, end, sums);
        else
            visitCell(key, scratch, begin, end, sums);
    }

    // A block: its sums from the cache when a pass saw it with the same balls and place, else visited and kept.
    void visitBlock(const CellKey& key, Scratch& scratch, size_t begin, size_t end, Sums& sums)
    {
        BlockKeyBuilder k;
        for (const int64_t v : {key.i, key.j, key.k, int64_t(key.level), int64_t(depth_), int64_t(options_.leaf),
                                int64_t(options_.criterion), int64_t(reinterpret_cast<uintptr_t>(&local_.kernel()))})
            k.add(uint64_t(v));
        for (const double v :
             {edges_[0], local_.threshold(), rounding_.maxDensity, rounding_.minRadius, rounding_.position})
            k.add(v);
        for (size_t n = begin; n < end; ++n)
            k.add(local_.balls()[scratch.ids[n]]);
        const BlockKey blockKey = k.key();
        BlockSums block;
        if (options_.blocks->find(blockKey, block)) {
            sums.add(block, key.level);
            return;
        }
        Sums own;
        visitCell(key, scratch, begin, end, own);
        if (!overBudget_.load())
            options_.blocks->store(blockKey, own.block(key.level, depth_));
        sums.add(own);
    }

    void visitCell(const CellKey& key, Scratch& scratch, size_t begin, size_t end, Sums& sums)
    {
        PodStack<uint32_t>& ids = scratch.ids;
        if (!countVisit(sums, key.level))
            return;
        const Box box = boxOf(key);
        const uint32_t* kept = ids.data() + begin;
        const size_t count = end - begin;
        const bool finest = key.level == depth_;
        const double slack = rounding_.value(count);
        Range enclosure = inclusion(local_, box, kept, count, options_.criterion);
        countInclusion(sums, count);
        CellState state = classify(enclosure, slack);
        if (finest && state == CellState::Undetermined && options_.criterion != Criterion::Tight) {
            // Finest cells are judged alike under every criterion, so the estimate depends on depth only.
            enclosure = inclusion(local_, box, kept, count, Criterion::Tight);
            state = classify(enclosure, slack);
            sums.evaluations += 2;
            sums.ballTerms += 2 * count;
        }
        OctreeCell* cell = recordCell(key, box, state, enclosure, count);
        if (state == CellState::Inside) {
            ++sums.insideAt[size_t(key.level)];
            if (cell) {
                cell->fraction = 1;
                cell->certified = {1, 1};
            }
            return;
        }
        if (state == CellState::Outside)
            return;
        if (finest) {
            const LeafEstimate leaf = leafOf(box, kept, count);
            addLeaf(leaf, count, sums);
            if (cell) {
                cell->fraction = leaf.fraction;
                cell->certified = leaf.certified;
            }
            return;
        }
        ++sums.splitAt[size_t(key.level)];
        if (cell)
            cell->split = true;
        if (const int k = depth_ - key.level; options_.successiveDepths && k <= kCoarseLevels)
            addCoarseEstimate(k, box, kept, count, enclosure, slack, sums);
        if (key.level < kSpawnLevels && !record_)
            visitChildrenInParallel(key, ids, begin, end, sums);
        else if (key.level + 1 == depth_ && !record_)
            visitFinestChildren(key, scratch, begin, end, sums);
        else
            visitChildren(key, scratch, begin, end, sums);
    }

    // This undetermined cell is a finest cell of the run at depth - k: add what that run would count for it.
    void addCoarseEstimate(int k, const Box& box, const uint32_t* kept, size_t count, Range enclosure, double slack,
                           Sums& sums)
    {
        if (options_.criterion != Criterion::Tight) {
            enclosure = inclusion(local_, box, kept, count, Criterion::Tight);
            sums.evaluations += 2;
            sums.ballTerms += 2 * count;
        }
        const CellState state = classify(enclosure, slack);
        if (state == CellState::Inside) {
            sums.coarseInside[k] += 1;
        } else if (state == CellState::Undetermined) {
            sums.coarseFraction[k] += leafFraction(local_, box, kept, count, options_.leaf);
            if (options_.leaf != LeafRule::Half) {
                ++sums.evaluations;
                sums.ballTerms += count;
            }
        }
    }

    void visitChildren(const CellKey& key, Scratch& scratch, size_t begin, size_t end, Sums& sums)
    {
        PodStack<uint32_t>& ids = scratch.ids;
        PodStack<HalfDistances>& halves = scratch.halves;
        const size_t halvesBegin = halves.size();
        halfDistances(key, ids, begin, end, halves);
        const BallArrays& a = local_.arrays();
        for (int c = 0; c < 8; ++c) {
            const CellKey ck = child(key, c);
            const int hx = c & 1, hy = (c >> 1) & 1, hz = (c >> 2) & 1;
            const size_t childBegin = ids.size();
            ids.resize(childBegin + (end - begin));
            uint32_t* out = ids.data() + childBegin;
            const HalfDistances* h = halves.data() + halvesBegin;
            size_t kept = 0;
            for (size_t k = begin; k < end; ++k, ++h) {
                const uint32_t i = ids[k];
                out[kept] = i;
                kept += h->d[0][hx] + h->d[1][hy] + h->d[2][hz] < a.reachSq[i];
            }
            ids.resize(childBegin + kept);
            if (ids.size() > childBegin)
                visit(ck, scratch, childBegin, ids.size(), sums);
            else if (countVisit(sums, ck.level)) // a child that meets no sphere is outside: F = -T0 there
                recordCell(ck, boxOf(ck), CellState::Outside, {-local_.threshold(), -local_.threshold()}, 0);
            ids.resize(childBegin);
        }
        halves.resize(halvesBegin);
    }

    // The eight finest children at once: most visits are finest cells, and judging them in one pass over the
    // parent's balls (with the tight inclusion, as every finest cell is judged) saves the per-child
    // culling, recursion and per-ball distance work. The numbers are those of visiting each child.
    void visitFinestChildren(const CellKey& key, Scratch& scratch, size_t begin, size_t end, Sums& sums)
    {
        const Box parent = boxOf(key);
        const Vec3 mid = boxOf(child(key, 0)).hi;
        const double lo[3] = {parent.lo.x(), parent.lo.y(), parent.lo.z()};
        const double m[3] = {mid.x(), mid.y(), mid.z()};
        const double hi[3] = {parent.hi.x(), parent.hi.y(), parent.hi.z()};
        Range sumsOf[8];
        uint32_t meets[8];
        const uint32_t* ids = scratch.ids.data() + begin;
        const size_t count = end - begin;
        local_.kernel().tightSumOctants(lo, m, hi, local_.arrays().view(), ids, count, sumsOf, meets);
        const double t0 = local_.threshold();
        for (int c = 0; c < 8; ++c) {
            if (!countVisit(sums, depth_) || meets[c] == 0)
                continue; // a child that meets no sphere is outside: F = -T0 there
            sums.evaluations += 2;
            sums.ballTerms += 2 * meets[c];
            const CellState state = classify(Range{sumsOf[c].lo - t0, sumsOf[c].hi - t0}, rounding_.value(meets[c]));
            if (state == CellState::Inside) {
                ++sums.insideAt[size_t(depth_)];
            } else if (state == CellState::Undetermined) {
                // The parent's balls serve the leaf: those that miss the child are farther than R from it and add
                // exactly 0 to F, its derivatives and its Hessian enclosure, so culling them first would change
                // no bit.
                addLeaf(leafOf(boxOf(child(key, c)), ids, count), count, sums);
            }
        }
    }

    void visitChildrenInParallel(const CellKey& key, const PodStack<uint32_t>& ids, size_t begin, size_t end,
                                 Sums& sums)
    {
        Sums childSums[8];
        tbb::task_group group;
        for (int c = 0; c < 8; ++c) {
            group.run([&, c] {
                const CellKey ck = child(key, c);
                Scratch own;
                own.ids.reserve(4 * (end - begin) + 64);
                keepMeeting(boxOf(ck), ids, begin, end, own.ids);
                if (!own.ids.empty())
                    visit(ck, own, 0, own.ids.size(), childSums[c]);
                else
                    countVisit(childSums[c], ck.level);
            });
        }
        group.wait();
        for (const Sums& s : childSums)
            sums.add(s);
    }

    OctreeCell* recordCell(const CellKey& key, const Box& box, CellState state, const Range& enclosure, size_t count)
    {
        if (!record_)
            return nullptr;
        if (record_->cells.size() >= maxCells_) {
            record_->truncated = true;
            overBudget_.store(true);
            return nullptr;
        }
        OctreeCell cell;
        cell.box = box;
        cell.level = key.level;
        cell.state = state;
        cell.enclosure = enclosure;
        cell.balls = uint32_t(count);
        record_->cells.push_back(cell);
        return &record_->cells.back();
    }

    const SubdivisionOptions& options_;
    OctreeRecord* record_;
    size_t maxCells_;
    int depth_ = 0;
    LatticeBasis basis_;
    Field local_; // the balls in lattice coordinates
    RoundingBound rounding_;
    int blockLevel_ = -1;              // the level whose cells the block cache keeps; -1: none
    double edges_[kMaxDepth + 2] = {}; // cell edge per level
    int64_t span_[kMaxDepth + 2] = {}; // finest cells along an edge, per level
    std::atomic<uint64_t> visitedShared_{0};
    std::atomic<bool> overBudget_{false};
};

} // namespace

VolumeResult subdivide(const Field& field, const SubdivisionOptions& options, OctreeRecord* record, size_t maxCells)
{
    Subdivision s(field, options, record, maxCells);
    return s.run();
}

} // namespace mv::detail
