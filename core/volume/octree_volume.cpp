#include "volume/octree_volume.h"

#include "error.h"

#include <tbb/task_group.h>

#include <atomic>
#include <chrono>
#include <cmath>

namespace mv {

namespace {

// Subtrees above this level run as separate tasks; below it a task recurses alone. 8^3 = 512 tasks
// keep two cores busy, and since the reduction tree is fixed the sum does not depend on scheduling.
constexpr int kSpawnLevels = 3;
constexpr int kMaxDepth = 40; // cell indices stay exact in int64 and doubles

struct Sums {
    double insideUnits = 0; // inside volume in finest-cell units: exact, so its order does not matter
    double fractionSum = 0; // leaf estimates of undetermined finest cells, in the same units
    CellCounts cells;
    uint64_t evaluations = 0;
    uint64_t ballTerms = 0;

    void add(const Sums& o)
    {
        insideUnits += o.insideUnits;
        fractionSum += o.fractionSum;
        cells.inside += o.cells.inside;
        cells.undetermined += o.cells.undetermined;
        cells.visited += o.cells.visited;
        evaluations += o.evaluations;
        ballTerms += o.ballTerms;
    }
};

// A cell by integer coordinates at its level, so that every frame and every path computes the same
// bounds for the same cell.
struct CellKey {
    int64_t i = 0, j = 0, k = 0;
    int level = 0;
};

class Subdivision {
public:
    Subdivision(const Field& field, const SubdivisionOptions& options, OctreeRecord* record, size_t maxCells)
        : field_(field), options_(options), record_(record), maxCells_(maxCells)
    {
        root_ = subdivisionRoot(field.bounds(), options, depth_);
        rootEdge_ = root_.size().x();
        if (options.eps > 0) {
            origin_ = Vec3::Zero();
            for (int a = 0; a < 3; ++a)
                rootIndex_[a] = int64_t(std::llround(root_.lo[a] / rootEdge_));
        } else {
            origin_ = root_.lo;
        }
    }

    VolumeResult run()
    {
        const auto start = std::chrono::steady_clock::now();
        std::vector<uint32_t> ids(field_.balls().size());
        for (uint32_t i = 0; i < ids.size(); ++i)
            ids[i] = i;
        Sums sums;
        if (!ids.empty())
            visit(CellKey{rootIndex_[0], rootIndex_[1], rootIndex_[2], 0}, ids, 0, ids.size(), sums);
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
    double edgeAt(int level) const { return std::ldexp(rootEdge_, -level); }
    double leafEdge() const { return edgeAt(depth_); }

    Box boxOf(const CellKey& key) const
    {
        const double e = edgeAt(key.level);
        const Vec3 lo = origin_ + Vec3(double(key.i) * e, double(key.j) * e, double(key.k) * e);
        const Vec3 hi = origin_ + Vec3(double(key.i + 1) * e, double(key.j + 1) * e, double(key.k + 1) * e);
        return Box{lo, hi};
    }

    static CellKey child(const CellKey& key, int c)
    {
        return {2 * key.i + (c & 1), 2 * key.j + ((c >> 1) & 1), 2 * key.k + ((c >> 2) & 1), key.level + 1};
    }

    // Appends to ids the balls of ids[begin, end) whose influence sphere meets the box.
    void keepMeeting(const Box& box, std::vector<uint32_t>& ids, size_t begin, size_t end) const
    {
        const BallArrays& a = field_.arrays();
        for (size_t k = begin; k < end; ++k) {
            const uint32_t i = ids[k];
            if (squaredDistance(box, Vec3(a.x[i], a.y[i], a.z[i])) < a.radiusSq[i])
                ids.push_back(i);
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

    void visit(const CellKey& key, std::vector<uint32_t>& ids, size_t begin, size_t end, Sums& sums)
    {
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
            sums.insideUnits += std::ldexp(1.0, 3 * (depth_ - key.level));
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
        if (key.level < kSpawnLevels && !record_)
            visitChildrenInParallel(key, ids, begin, end, sums);
        else
            visitChildren(key, ids, begin, end, sums);
    }

    void visitChildren(const CellKey& key, std::vector<uint32_t>& ids, size_t begin, size_t end, Sums& sums)
    {
        for (int c = 0; c < 8; ++c) {
            const CellKey ck = child(key, c);
            const size_t childBegin = ids.size();
            keepMeeting(boxOf(ck), ids, begin, end);
            if (ids.size() > childBegin)
                visit(ck, ids, childBegin, ids.size(), sums);
            else if (countVisit(sums)) // a child that meets no sphere is outside: F = -T0 there
                recordCell(ck, boxOf(ck), CellState::Outside, {-field_.threshold(), -field_.threshold()}, 0);
            ids.resize(childBegin);
        }
    }

    void visitChildrenInParallel(const CellKey& key, const std::vector<uint32_t>& ids, size_t begin, size_t end,
                                 Sums& sums)
    {
        Sums childSums[8];
        tbb::task_group group;
        for (int c = 0; c < 8; ++c) {
            group.run([&, c] {
                const CellKey ck = child(key, c);
                std::vector<uint32_t> own(ids.begin() + std::ptrdiff_t(begin), ids.begin() + std::ptrdiff_t(end));
                const size_t n = own.size();
                keepMeeting(boxOf(ck), own, 0, n);
                if (own.size() > n)
                    visit(ck, own, n, own.size(), childSums[c]);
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
        // The smallest cube of edge eps * 2^D, aligned to multiples of its edge, that holds the bounds.
        for (int d = 0; d <= kMaxDepth; ++d) {
            const double edge = std::ldexp(options.eps, d);
            if (edge < extent)
                continue;
            const Vec3 lo = (bounds.lo / edge).array().floor().matrix() * edge;
            if (((lo.array() + edge) >= bounds.hi.array()).all()) {
                depthOut = d;
                return Box{lo, lo + Vec3::Constant(edge)};
            }
        }
        throw BudgetError("eps " + std::to_string(options.eps) + " is too small for the scene: it would need more than " +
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
