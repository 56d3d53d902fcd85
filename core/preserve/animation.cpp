#include "preserve/animation.h"

#include "error.h"
#include "field/field.h"
#include "field/kernel.h"
#include "graph/partition_union.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mv {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::vector<Ball> gather(const std::vector<Ball>& balls, const std::vector<uint32_t>& ids)
{
    std::vector<Ball> out;
    out.reserve(ids.size());
    for (uint32_t i : ids)
        out.push_back(balls[i]);
    return out;
}

// dlog V / dlog s for one ball alone when the controlled parameters grow by s: R scales the sphere (3), q
// lowers the level T0 / q at which the kernel is cut. The first step of the faster solver uses it.
double volumeExponent(const Kernel& kernel, double threshold, const std::vector<Ball>& balls, Control control)
{
    double exponent = control == Control::Q ? 0.0 : 3.0;
    if (control == Control::R)
        return exponent;
    double q = 0;
    for (const Ball& b : balls)
        q += b.density;
    q /= double(balls.size());
    const double level = threshold / q;
    constexpr double h = 0.05;
    if (level * (1 + h) < 1) {
        const double hi = kernel.radiusAtLevel(level * (1 - h)), lo = kernel.radiusAtLevel(level * (1 + h));
        if (hi > 0 && lo > 0)
            return exponent + 3 * (std::log(hi) - std::log(lo)) / (std::log(1 + h) - std::log(1 - h));
    }
    return exponent + 1;
}

struct SolvedSet {
    SetResult result;
    std::vector<double> weights; // aligned with result.balls
    std::vector<Ball> balls;     // the set's balls after the solve, aligned with result.balls
};

} // namespace

const char* toString(TargetRule rule)
{
    return rule == TargetRule::Carried ? "carried" : "measured";
}

PreserveOptions preserveOptionsOf(const Scene& scene)
{
    PreserveOptions o;
    o.mode = scene.preserve.mode;
    o.coefficients = scene.preserve.coefficients;
    o.solver.tolerance = scene.preserve.tolerance;
    return o;
}

struct PreservingAnimation::State {
    Scene scene; // a copy: the caller's scene may go away
    PreserveOptions options;
    const Kernel& kernel;
    SetVolumeOptions volume;
    double latticeError = 0;
    int frames = 1;
    int frame = 0; // the next frame to compute
    std::vector<Ball> balls;   // after the last computed frame
    Partition blocks;          // components of the last frame's final graph
    std::vector<double> blockTarget, blockVolume;

    State(const Scene& s, PreserveOptions o)
        : scene(s), options(std::move(o)), kernel(kernelByName(s.kernel))
    {
        frames = options.frames > 0 ? options.frames : std::max(1, scene.animation.frames);
        if (!(options.solver.tolerance > 0))
            throw InputError("the tolerance must be > 0, got " + std::to_string(options.solver.tolerance));
        if (options.mode == PreserveMode::Local && (options.coefficients.empty() || !(options.coefficients[0] > 0)))
            throw InputError("local mode needs coefficients with c_0 > 0");
        for (double c : options.coefficients)
            if (!(c >= 0) || !std::isfinite(c))
                throw InputError("the coefficients must be finite and >= 0");
        volume.cellBudget = options.cellBudget;
        volume.leaf = options.measureLeaf;
    }

    double measure(const std::vector<Ball>& set) const
    {
        return setVolume(set, kernel, scene.threshold, volume).volume;
    }

    bool reached(double v, double target) const
    {
        return std::fabs(v - target) <= options.solver.tolerance * target;
    }

    WeightOptions weightOptions() const
    {
        WeightOptions w;
        w.scheme = options.mode == PreserveMode::Global ? WeightScheme::Equal : options.localWeights;
        w.coefficients = options.coefficients;
        return w;
    }

    // The coarsest lattice whose plain linear-rule estimate (not an extrapolation of it) has an estimated
    // relative error within the request. Each run at depth d also gives the estimates at d - 1 and d - 2; with
    // the linear rule's h^2 convergence, V_d is off by about (V_d - V_(d-1)) / 3.
    void chooseLattice(const std::vector<Ball>& frame0)
    {
        if (options.eps > 0) {
            volume.eps = options.eps;
            // Refused before any work, like metavol volume --eps: frame 0 measured whole on this lattice must fit
            // the budget (a set's measurement is a part of it). A too-small eps throws from subdivisionRoot.
            SubdivisionOptions s;
            s.eps = options.eps;
            s.cellBudget = options.cellBudget;
            const double predicted = predictVisitedCells(Field(frame0, kernel, scene.threshold), s);
            if (predicted > double(options.cellBudget)) {
                char text[160];
                std::snprintf(text, sizeof text,
                              "a lattice of leaf edge %g would visit about %.3g cells to measure frame 0, past the "
                              "budget of %llu cells; use a larger eps",
                              options.eps, predicted, (unsigned long long)options.cellBudget);
                throw BudgetError(text);
            }
            return;
        }
        const double wanted = options.latticeRelError > 0 ? options.latticeRelError
                                                          : kLatticeErrorPerTolerance * options.solver.tolerance;
        const Field field(frame0, kernel, scene.threshold);
        // The lattice is judged by the linear rule's plain estimate, whatever rule measures the sets: the
        // quadratic measure (extrapolated) is more accurate on that lattice than this estimate says, whereas
        // judged by the quadratic rule's own plain estimate the lattice came out too coarse for it (a true drift
        // of 7e-3 on ten-merge).
        constexpr LeafRule kJudge = LeafRule::Linear;
        SubdivisionOptions s;
        s.criterion = volume.criterion;
        s.leaf = kJudge;
        s.cellBudget = options.cellBudget;
        VolumeResult r;
        double error = 0;
        const double f = std::ldexp(1.0, convergenceOrder(kJudge));
        for (int depth = 4; depth <= 24; ++depth) {
            s.depth = depth;
            r = subdivisionVolume(field, s);
            const double d1 = r.volume - r.coarser[0], d0 = r.coarser[0] - r.coarser[1];
            error = std::isnan(d0) ? r.upper - r.lower : std::max(std::fabs(d1) / (f - 1), std::fabs(d0) / (f * (f - 1)));
            if (r.upper == 0 || error <= wanted * r.volume)
                break;
            if (double(r.cells.visited) * 4.5 > double(options.cellBudget))
                break; // the next depth would pass the budget: keep this one, its error is reported
        }
        volume.eps = r.leafEdge > 0 ? r.leafEdge : 1.0;
        latticeError = r.volume > 0 ? error / r.volume : 0;
    }

    // Solves one set from the frame's balls (before any adjustment of this frame).
    SolvedSet solveSet(const std::vector<uint32_t>& ids, double target, const double* knownVolume,
                       const std::vector<Ball>& frameBalls, const MetaballGraph& graph,
                       const std::vector<char>& moving) const
    {
        const auto start = Clock::now();
        SolvedSet out;
        out.result.balls = ids;
        out.result.target = target;
        out.balls = gather(frameBalls, ids);
        out.weights.assign(ids.size(), 0.0);
        double v0 = 0;
        if (knownVolume) {
            v0 = *knownVolume;
        } else {
            v0 = measure(out.balls);
            ++out.result.evaluations;
        }
        out.result.volume = v0;
        if (options.mode != PreserveMode::None && !reached(v0, target) && target > 0) {
            out.weights = setWeights(graph, ids, moving, weightOptions());
            SolverOptions solver = options.solver;
            solver.volumeExponent = volumeExponent(kernel, scene.threshold, out.balls, solver.control);
            const std::vector<Ball> base = out.balls;
            const SolveResult r = solveMu(
                [&](double mu) { return measure(scaledBalls(base, out.weights, mu, solver.control)); }, target, v0,
                out.weights, solver);
            out.result.solved = true;
            out.result.mu = r.mu;
            out.result.volume = r.volume;
            out.result.evaluations += r.evaluations;
            out.balls = scaledBalls(base, out.weights, r.mu, solver.control);
        }
        out.result.reached = target > 0 ? reached(out.result.volume, target) : out.result.volume == 0;
        out.result.seconds = secondsSince(start);
        return out;
    }

    FrameResult firstFrame()
    {
        balls = scene.ballsAtFrame(0);
        chooseLattice(balls);
        const MetaballGraph graph = buildMetaballGraph(balls);
        blocks = connectedComponents(graph);
        blockTarget.assign(blocks.size(), 0.0);
        blockVolume.assign(blocks.size(), 0.0);
        std::vector<SolvedSet> sets(blocks.size());
        tbb::parallel_for(size_t(0), blocks.size(), [&](size_t b) {
            const auto start = Clock::now();
            SolvedSet& s = sets[b];
            s.result.balls = blocks[b];
            s.balls = gather(balls, blocks[b]);
            s.weights.assign(blocks[b].size(), 0.0);
            s.result.volume = s.result.target = measure(s.balls);
            s.result.evaluations = 1;
            s.result.seconds = secondsSince(start);
        });
        for (size_t b = 0; b < blocks.size(); ++b)
            blockTarget[b] = blockVolume[b] = sets[b].result.volume;
        return assemble(0, sets, std::vector<char>(balls.size(), 0));
    }

    FrameResult assemble(int index, std::vector<SolvedSet>& sets, const std::vector<char>& moving) const
    {
        FrameResult f;
        f.frame = index;
        f.balls.resize(balls.size());
        for (uint32_t s = 0; s < sets.size(); ++s) {
            const SolvedSet& set = sets[s];
            for (size_t k = 0; k < set.result.balls.size(); ++k) {
                BallResult& b = f.balls[set.result.balls[k]];
                b.ball = set.balls[k];
                b.weight = set.weights[k];
                b.set = s;
                b.moving = moving[set.result.balls[k]] != 0;
            }
            f.totalTarget += set.result.target;
            f.totalVolume += set.result.volume;
            f.evaluations += set.result.evaluations;
            f.sets.push_back(std::move(sets[s].result));
        }
        return f;
    }

    FrameResult step()
    {
        const auto start = Clock::now();
        const int t = frame;
        // Step 2: move. R and q are carried from the previous frame.
        std::vector<Ball> now = balls;
        const std::vector<Ball> placed = scene.ballsAtFrame(t);
        std::vector<char> moving(now.size(), 0);
        for (size_t i = 0; i < now.size(); ++i) {
            moving[i] = placed[i].center != now[i].center ? 1 : 0;
            now[i].center = placed[i].center;
        }
        // Step 3: classify, and unite with the previous partition.
        const MetaballGraph graph = buildMetaballGraph(now);
        Partition united = unionPartitions(blocks, connectedComponents(graph), now.size());

        // A previous block whose balls are all still in place kept its field, hence its volume.
        const std::vector<uint32_t> unitedOf = blockIndex(united, now.size());
        std::vector<double> targets(united.size(), 0.0);
        std::vector<int> previousCount(united.size(), 0);
        std::vector<int> previousIndex(united.size(), -1);
        for (size_t b = 0; b < blocks.size(); ++b) {
            const uint32_t u = unitedOf[blocks[b].front()];
            targets[u] += options.target == TargetRule::Carried ? blockTarget[b] : blockVolume[b];
            ++previousCount[u];
            previousIndex[u] = int(b);
        }
        auto knownVolume = [&](size_t u) -> const double* {
            if (previousCount[u] != 1)
                return nullptr;
            for (uint32_t i : united[u])
                if (moving[i])
                    return nullptr;
            return &blockVolume[size_t(previousIndex[u])];
        };

        // Step 4: solve every set; they share no ball, so they run side by side.
        std::vector<SolvedSet> sets(united.size());
        tbb::parallel_for(size_t(0), united.size(), [&](size_t u) {
            sets[u] = solveSet(united[u], targets[u], knownVolume(u), now, graph, moving);
        });

        // Grown radii may join sets solved apart: join them and solve the joined set again from this frame's
        // balls. Each round lowers the number of sets, so this ends.
        for (;;) {
            std::vector<Ball> solved = now;
            for (const SolvedSet& s : sets)
                for (size_t k = 0; k < s.result.balls.size(); ++k)
                    solved[s.result.balls[k]] = s.balls[k];
            const Partition finalParts = connectedComponents(buildMetaballGraph(solved));
            if (refines(finalParts, united, now.size()))
                break;
            const Partition joined = unionPartitions(united, finalParts, now.size());
            const std::vector<uint32_t> joinedOf = blockIndex(joined, now.size());
            std::vector<std::vector<size_t>> parts(joined.size());
            for (size_t u = 0; u < united.size(); ++u)
                parts[joinedOf[united[u].front()]].push_back(u);
            std::vector<SolvedSet> next(joined.size());
            std::vector<size_t> redo;
            for (size_t j = 0; j < joined.size(); ++j) {
                if (parts[j].size() == 1)
                    next[j] = std::move(sets[parts[j].front()]);
                else
                    redo.push_back(j);
            }
            std::vector<SolvedSet> old = std::move(sets);
            tbb::parallel_for(size_t(0), redo.size(), [&](size_t r) {
                const size_t j = redo[r];
                double target = 0;
                int spent = 0, merges = 0;
                double seconds = 0;
                for (size_t u : parts[j]) {
                    target += old[u].result.target;
                    spent += old[u].result.evaluations;
                    merges += old[u].result.merges;
                    seconds += old[u].result.seconds;
                }
                next[j] = solveSet(joined[j], target, nullptr, now, graph, moving);
                next[j].result.evaluations += spent;
                next[j].result.merges = merges + int(parts[j].size()) - 1;
                next[j].result.seconds += seconds;
            });
            united = joined;
            sets = std::move(next);
        }

        // The next frame's previous partition: the final graph's components. A set that came apart shares its
        // target among its pieces in proportion to their measured volumes.
        balls = now;
        for (const SolvedSet& s : sets)
            for (size_t k = 0; k < s.result.balls.size(); ++k)
                balls[s.result.balls[k]] = s.balls[k];
        blocks = connectedComponents(buildMetaballGraph(balls));
        blockTarget.assign(blocks.size(), 0.0);
        blockVolume.assign(blocks.size(), 0.0);
        const std::vector<uint32_t> setOf = blockIndex(united, balls.size());
        std::vector<std::vector<size_t>> pieces(united.size());
        for (size_t b = 0; b < blocks.size(); ++b)
            pieces[setOf[blocks[b].front()]].push_back(b);
        tbb::parallel_for(size_t(0), united.size(), [&](size_t u) {
            SetResult& r = sets[u].result;
            if (pieces[u].size() == 1) {
                blockTarget[pieces[u].front()] = r.target;
                blockVolume[pieces[u].front()] = r.volume;
                return;
            }
            double sum = 0;
            for (size_t b : pieces[u]) {
                blockVolume[b] = measure(gather(balls, blocks[b]));
                ++r.evaluations;
                sum += blockVolume[b];
            }
            for (size_t b : pieces[u])
                blockTarget[b] = sum > 0 ? r.target * blockVolume[b] / sum : r.target / double(pieces[u].size());
        });

        FrameResult f = assemble(t, sets, moving);
        f.seconds = secondsSince(start);
        return f;
    }
};

PreservingAnimation::PreservingAnimation(const Scene& scene, PreserveOptions options)
    : state_(std::make_unique<State>(scene, std::move(options)))
{
}

PreservingAnimation::~PreservingAnimation() = default;

int PreservingAnimation::frames() const
{
    return state_->frames;
}

bool PreservingAnimation::finished() const
{
    return state_->frame >= state_->frames;
}

FrameResult PreservingAnimation::next()
{
    if (finished())
        throw std::logic_error("the animation has no frame left");
    const auto start = Clock::now();
    FrameResult f = state_->frame == 0 ? state_->firstFrame() : state_->step();
    if (state_->frame == 0)
        f.seconds = secondsSince(start);
    ++state_->frame;
    return f;
}

double PreservingAnimation::leafEdge() const
{
    return state_->volume.eps;
}

double PreservingAnimation::latticeError() const
{
    return state_->latticeError;
}

const PreserveOptions& PreservingAnimation::options() const
{
    return state_->options;
}

std::vector<FrameResult> runAnimation(const Scene& scene, const PreserveOptions& options,
                                      const std::function<void(const FrameResult&)>& onFrame)
{
    PreservingAnimation animation(scene, options);
    std::vector<FrameResult> frames;
    while (!animation.finished()) {
        frames.push_back(animation.next());
        if (onFrame)
            onFrame(frames.back());
    }
    return frames;
}

} // namespace mv
