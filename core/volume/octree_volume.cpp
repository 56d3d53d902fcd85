#include "volume/octree_volume.h"

#include "error.h"

#include <tbb/task_group.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <cstdio>

namespace mv {

namespace {

// Subtrees above this level run as separate tasks; below it a task recurses alone. 8^3 = 512 tasks
// keep two cores busy, and since the reduction tree is fixed the sum does not depend on scheduling.
constexpr int kSpawnLevels = 3;
constexpr int kMaxDepth = 40; // cell indices stay exact in int64 and doubles
constexpr int kCoarseLevels = 2;

struct Sums {
    double insideUnits = 0; // inside volume in finest-cell units: exact, so its order does not matter
    double fractionSum = 0; // leaf estimates of undetermined finest cells, in the same units
    // The same two sums for the estimates at depth - 1 and depth - 2, in their own cell units: a run at
    // depth D gives the estimates a run at D - 1 or D - 2 would give, at little extra cost.
    double coarseInside[kCoarseLevels + 1] = {};
    double coarseFraction[kCoarseLevels + 1] = {};
    CellCounts cells;
    uint64_t evaluations = 0;
    uint64_t ballTerms = 0;

    void add(const Sums& o)
    {
        insideUnits += o.insideUnits;
        fractionSum += o.fractionSum;
        for (int k = 1; k <= kCoarseLevels; ++k) {
            coarseInside[k] += o.coarseInside[k];
            coarseFraction[k] += o.coarseFraction[k];
        }
        cells.inside += o.cells.inside;
        cells.undetermined += o.cells.undetermined;
        cells.visited += o.cells.visited;
        evaluations += o.evaluations;
        ballTerms += o.ballTerms;
    }
};

// A cell by the integer coordinates of its lower corner on the finest lattice, and its level, so that
// every path computes the same bounds for the same cell.
struct CellKey {
    int64_t i = 0, j = 0, k = 0;
    int level = 0;
};

// A stack of plain values that grows without zero-filling: the recursion pushes and pops the kept balls of
// each level millions of times, and std::vector::resize would clear every slot it adds.
template <typename T>
class PodStack {
public:
    size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    T* data() { return data_.get(); }
    const T* data() const { return data_.get(); }
    T& operator[](size_t i) { return data_[i]; }
    const T& operator[](size_t i) const { return data_[i]; }
    void resize(size_t n)
    {
        reserve(n);
        size_ = n;
    }
    void push_back(const T& v)
    {
        reserve(size_ + 1);
        data_[size_++] = v;
    }
    void reserve(size_t n)
    {
        if (n <= capacity_)
            return;
        const size_t grown = std::max(n, 2 * capacity_ + 16);
        std::unique_ptr<T[]> bigger(new T[grown]);
        std::copy(data_.get(), data_.get() + size_, bigger.get());
        data_ = std::move(bigger);
        capacity_ = grown;
    }

private:
    std::unique_ptr<T[]> data_;
    size_t size_ = 0;
    size_t capacity_ = 0;
};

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
        : field_(field), options_(options), record_(record), maxCells_(maxCells)
    {
        root_ = subdivisionRoot(field.bounds(), options, depth_);
        rootEdge_ = root_.size().x();
        for (int level = 0; level <= kMaxDepth + 1; ++level) {
            edges_[level] = std::ldexp(rootEdge_, -level);
            units_[level] = std::ldexp(1.0, 3 * std::max(0, depth_ - level));
            span_[level] = level <= depth_ ? int64_t(1) << (depth_ - level) : 0;
        }
        leafEdge_ = edges_[depth_];
        if (options.eps > 0) {
            // Corners are integer multiples of eps from the origin, so a cell has the same bounds, to the
            // bit, whatever the root: frames whose bounds differ still share their finest cells.
            origin_ = Vec3::Zero();
            leafEdge_ = options.eps;
            for (int a = 0; a < 3; ++a)
                rootIndex_[a] = int64_t(std::llround(root_.lo[a] / options.eps));
        } else {
            origin_ = root_.lo;
        }
    }

    VolumeResult run()
    {
        const auto start = std::chrono::steady_clock::now();
        Scratch scratch;
        scratch.ids.resize(field_.balls().size());
        for (uint32_t i = 0; i < scratch.ids.size(); ++i)
            scratch.ids[i] = i;
        Sums sums;
        if (!scratch.ids.empty())
            visit(CellKey{rootIndex_[0], rootIndex_[1], rootIndex_[2], 0}, scratch, 0, scratch.ids.size(), sums);
        if (overBudget_.load())
            throw BudgetError("the subdivision passed its budget of " + std::to_string(options_.cellBudget) +
                              " cells at depth " + std::to_string(depth_) +
                              "; use a smaller depth, a larger eps or a looser relative error");
        VolumeResult r;
        const double edge = leafEdge();
        const double unit = edge * edge * edge;
        r.lower = sums.insideUnits * unit;
        r.upper = r.lower + double(sums.cells.undetermined) * unit;
        r.volume = r.lower + sums.fractionSum * unit;
        for (int k = 1; k <= kCoarseLevels; ++k) {
            // No estimate above the root: depth 0 or 1 (and an empty scene, whose depth is 0) has none.
            if (depth_ < k) {
                r.coarser[k - 1] = NAN;
                continue;
            }
            const double e = edgeAt(depth_ - k);
            r.coarser[k - 1] = (sums.coarseInside[k] + sums.coarseFraction[k]) * e * e * e;
        }
        r.cells = sums.cells;
        r.evaluations = sums.evaluations;
        r.ballTerms = sums.ballTerms;
        r.depth = depth_;
        r.leafEdge = edge;
        r.root = root_;
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return r;
    }

private:
    double edgeAt(int level) const { return edges_[level]; }
    double leafEdge() const { return leafEdge_; }

    Box boxOf(const CellKey& key) const
    {
        const double e = leafEdge_;
        const int64_t n = span_[key.level];
        const Vec3 lo = origin_ + Vec3(double(key.i) * e, double(key.j) * e, double(key.k) * e);
        const Vec3 hi = origin_ + Vec3(double(key.i + n) * e, double(key.j + n) * e, double(key.k + n) * e);
        return Box{lo, hi};
    }

    CellKey child(const CellKey& key, int c) const
    {
        const int64_t h = span_[key.level + 1];
        return {key.i + h * (c & 1), key.j + h * ((c >> 1) & 1), key.k + h * ((c >> 2) & 1), key.level + 1};
    }

    // Appends to out the balls of ids[begin, end) whose influence sphere meets the box.
    void keepMeeting(const Box& box, const PodStack<uint32_t>& ids, size_t begin, size_t end,
                     PodStack<uint32_t>& out) const
    {
        const BallArrays& a = field_.arrays();
        for (size_t k = begin; k < end; ++k) {
            const uint32_t i = ids[k];
            if (squaredDistance(box, Vec3(a.x[i], a.y[i], a.z[i])) < a.radiusSq[i])
                out.push_back(i);
        }
    }

    // Appends one HalfDistances per ball of ids[begin, end) to out. The midplanes are the children's own
    // faces, so the culling agrees bit for bit with a box test against each child.
    void halfDistances(const CellKey& key, const PodStack<uint32_t>& ids, size_t begin, size_t end,
                       PodStack<HalfDistances>& out) const
    {
        const BallArrays& a = field_.arrays();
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

    bool countVisit(Sums& sums)
    {
        ++sums.cells.visited;
        if ((sums.cells.visited & 1023u) == 0) {
            if (visitedShared_.fetch_add(1024, std::memory_order_relaxed) + 1024 > options_.cellBudget)
                overBudget_.store(true);
        }
        return !overBudget_.load(std::memory_order_relaxed);
    }

    void visit(const CellKey& key, Scratch& scratch, size_t begin, size_t end, Sums& sums)
    {
        PodStack<uint32_t>& ids = scratch.ids;
        if (!countVisit(sums))
            return;
        const Box box = boxOf(key);
        const uint32_t* kept = ids.data() + begin;
        const size_t count = end - begin;
        const bool finest = key.level == depth_;
        Range enclosure = inclusion(field_, box, kept, count, options_.criterion);
        if (options_.criterion != Criterion::Range && count > 0) {
            sums.evaluations += 2;
            sums.ballTerms += 2 * count;
        }
        CellState state = classify(enclosure);
        if (finest && state == CellState::Undetermined && options_.criterion != Criterion::Tight) {
            // Finest cells are judged alike under every criterion, so the estimate depends on depth only.
            enclosure = inclusion(field_, box, kept, count, Criterion::Tight);
            state = classify(enclosure);
            sums.evaluations += 2;
            sums.ballTerms += 2 * count;
        }
        OctreeCell* cell = recordCell(key, box, state, enclosure, count);
        if (state == CellState::Inside) {
            ++sums.cells.inside;
            sums.insideUnits += units_[key.level];
            for (int k = 1; k <= kCoarseLevels; ++k)
                if (key.level <= depth_ - k)
                    sums.coarseInside[k] += units_[key.level + k];
            if (cell)
                cell->fraction = 1;
            return;
        }
        if (state == CellState::Outside)
            return;
        if (finest) {
            ++sums.cells.undetermined;
            const double fraction = leafFraction(field_, box, kept, count, options_.leaf);
            if (options_.leaf != LeafRule::Half) {
                ++sums.evaluations;
                sums.ballTerms += count;
            }
            sums.fractionSum += fraction;
            if (cell)
                cell->fraction = fraction;
            return;
        }
        if (cell)
            cell->split = true;
        if (const int k = depth_ - key.level; k <= kCoarseLevels)
            addCoarseEstimate(k, box, kept, count, enclosure, sums);
        if (key.level < kSpawnLevels && !record_)
            visitChildrenInParallel(key, ids, begin, end, sums);
        else if (key.level + 1 == depth_ && !record_)
            visitFinestChildren(key, scratch, begin, end, sums);
        else
            visitChildren(key, scratch, begin, end, sums);
    }

    // This undetermined cell is a finest cell of the run at depth - k: add what that run would count for it.
    void addCoarseEstimate(int k, const Box& box, const uint32_t* kept, size_t count, Range enclosure, Sums& sums)
    {
        if (options_.criterion != Criterion::Tight) {
            enclosure = inclusion(field_, box, kept, count, Criterion::Tight);
            sums.evaluations += 2;
            sums.ballTerms += 2 * count;
        }
        const CellState state = classify(enclosure);
        if (state == CellState::Inside) {
            sums.coarseInside[k] += 1;
        } else if (state == CellState::Undetermined) {
            sums.coarseFraction[k] += leafFraction(field_, box, kept, count, options_.leaf);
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
        const BallArrays& a = field_.arrays();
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
                kept += h->d[0][hx] + h->d[1][hy] + h->d[2][hz] < a.radiusSq[i];
            }
            ids.resize(childBegin + kept);
            if (ids.size() > childBegin)
                visit(ck, scratch, childBegin, ids.size(), sums);
            else if (countVisit(sums)) // a child that meets no sphere is outside: F = -T0 there
                recordCell(ck, boxOf(ck), CellState::Outside, {-field_.threshold(), -field_.threshold()}, 0);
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
        field_.kernel().tightSumOctants(lo, m, hi, field_.arrays().view(), scratch.ids.data() + begin, end - begin, sumsOf,
                                        meets);
        const double t0 = field_.threshold();
        for (int c = 0; c < 8; ++c) {
            if (!countVisit(sums) || meets[c] == 0)
                continue; // a child that meets no sphere is outside: F = -T0 there
            sums.evaluations += 2;
            sums.ballTerms += 2 * meets[c];
            const CellState state = classify(Range{sumsOf[c].lo - t0, sumsOf[c].hi - t0});
            if (state == CellState::Inside) {
                ++sums.cells.inside;
                sums.insideUnits += 1;
            } else if (state == CellState::Undetermined) {
                ++sums.cells.undetermined;
                // The parent's balls serve the leaf estimate: those that miss the child are farther than R from
                // its centre and add exactly 0 to F and to its gradient, so culling them first would change no bit.
                const Box box = boxOf(child(key, c));
                const size_t count = end - begin;
                sums.fractionSum += leafFraction(field_, box, scratch.ids.data() + begin, count, options_.leaf);
                if (options_.leaf != LeafRule::Half) {
                    ++sums.evaluations;
                    sums.ballTerms += count;
                }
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
                    countVisit(childSums[c]);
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

    const Field& field_;
    const SubdivisionOptions& options_;
    OctreeRecord* record_;
    size_t maxCells_;
    Box root_;
    int depth_ = 0;
    double rootEdge_ = 1;
    Vec3 origin_ = Vec3::Zero();
    int64_t rootIndex_[3] = {0, 0, 0};
    double edges_[kMaxDepth + 2] = {};  // cell edge per level
    double units_[kMaxDepth + 2] = {};  // finest cells per cell, per level
    int64_t span_[kMaxDepth + 2] = {};  // finest cells along an edge, per level
    double leafEdge_ = 1;
    std::atomic<uint64_t> visitedShared_{0};
    std::atomic<bool> overBudget_{false};
};

} // namespace

Box subdivisionRoot(const Box& bounds, const SubdivisionOptions& options, int& depthOut)
{
    if (bounds.empty()) {
        depthOut = 0;
        return Box{Vec3::Zero(), Vec3::Ones()};
    }
    const double extent = bounds.size().maxCoeff();
    if (options.eps > 0) {
        // The smallest cube of edge eps * 2^D with its corner on the eps lattice that holds the bounds. (A cube
        // aligned to multiples of its own edge can never straddle a coordinate plane through the origin.)
        const Vec3 lo = (bounds.lo / options.eps).array().floor().matrix() * options.eps;
        const double need = (bounds.hi - lo).maxCoeff();
        for (int d = 0; d <= kMaxDepth && lo.allFinite() && std::isfinite(need); ++d) {
            const double edge = std::ldexp(options.eps, d);
            if (edge >= need) {
                depthOut = d;
                return Box{lo, lo + Vec3::Constant(edge)};
            }
        }
        char eps[32];
        std::snprintf(eps, sizeof eps, "%g", options.eps);
        throw BudgetError("eps " + std::string(eps) + " is too small for the scene: it would need more than " +
                          std::to_string(kMaxDepth) + " levels");
    }
    if (options.depth < 0 || options.depth > kMaxDepth)
        throw BudgetError("depth " + std::to_string(options.depth) + " is out of range (0 to " +
                          std::to_string(kMaxDepth) + ")");
    depthOut = options.depth;
    const Vec3 half = Vec3::Constant(0.5 * extent);
    return Box{bounds.center() - half, bounds.center() + half};
}

VolumeResult subdivisionVolume(const Field& field, const SubdivisionOptions& options)
{
    Subdivision s(field, options, nullptr, 0);
    return s.run();
}

double predictVisitedCells(const Field& field, const SubdivisionOptions& options)
{
    int depth = 0;
    subdivisionRoot(field.bounds(), options, depth);
    constexpr int kProbe = 7;
    if (depth <= kProbe + 1)
        return 0; // small enough to run; the runtime budget still applies
    SubdivisionOptions probe = options;
    probe.eps = 0;
    probe.cellBudget = kDefaultCellBudget;
    // The probes run over the same root as the request (an eps root may differ from the bounding cube).
    const double fine = [&] {
        probe.depth = kProbe;
        return double(subdivisionVolume(field, probe).cells.visited);
    }();
    probe.depth = kProbe - 1;
    const double coarse = double(subdivisionVolume(field, probe).cells.visited);
    const double growth = std::clamp(fine / std::max(coarse, 1.0), 2.0, 8.0);
    return fine * std::pow(growth, depth - kProbe);
}

OctreeRecord recordOctree(const Field& field, const SubdivisionOptions& options, size_t maxCells)
{
    OctreeRecord record;
    Subdivision s(field, options, &record, maxCells);
    try {
        record.result = s.run();
    } catch (const BudgetError&) {
        if (!record.truncated)
            throw;
    }
    return record;
}

} // namespace mv
