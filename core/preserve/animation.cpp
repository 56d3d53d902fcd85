#include "preserve/animation.h"

#include "preserve/carving.h"

#include "graph/duty_coefficients.h"
#include "wall_clock.h"

#include "error.h"
#include "field/field.h"
#include "field/kernel.h"
#include "graph/partition_union.h"
#include "preserve/moving_balls.h"
#include "preserve/set_solve.h"

#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mv {

namespace {

std::vector<Ball> gather(const std::vector<Ball>& balls, const std::vector<uint32_t>& ids)
{
    std::vector<Ball> out;
    out.reserve(ids.size());
    for (uint32_t i : ids)
        out.push_back(balls[i]);
    return out;
}

bool anyMoving(const std::vector<uint32_t>& ids, const std::vector<char>& moving)
{
    for (uint32_t i : ids)
        if (moving[i])
            return true;
    return false;
}

// The balls of a frame with every set's solved parameters in place.
std::vector<Ball> withSolved(std::vector<Ball> balls, const std::vector<SolvedSet>& sets)
{
    for (const SolvedSet& s : sets)
        for (size_t k = 0; k < s.result.balls.size(); ++k)
            balls[s.result.balls[k]] = s.balls[k];
    return balls;
}

} // namespace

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
    SetSolver solver;
    double latticeError = 0;
    int frames = 1;
    int frame = 0;           // the next frame to compute
    std::vector<Ball> balls; // after the last computed frame
    Partition lastSets;      // the sets of the last frame's final graph
    std::vector<double> lastTargets, lastVolumes;
    std::vector<double> lastExponents; // of the solve that left each set, 0 when none did

    State(const Scene& s, PreserveOptions o)
        : scene(s), options(std::move(o)), solver(kernelByName(s.kernel), s.threshold, options)
    {
        frames = options.frames > 0 ? options.frames : std::max(1, scene.animation.frames);
        if (!(options.solver.tolerance > 0))
            throw InputError("the tolerance must be > 0, got " + std::to_string(options.solver.tolerance));
        if (options.mode == PreserveMode::Local)
            if (const auto problem = coefficientProblem(options.coefficients))
                throw InputError("local mode's coefficient c_" + std::to_string(problem->index) + ": " +
                                 problem->reason);
    }

    // Frame 0: the lattice, the partition, and every set's measured volume as its target.
    FrameResult firstFrame()
    {
        balls = scene.ballsAtFrame(0);
        latticeError = solver.chooseLattice(balls);
        lastSets = connectedComponents(balls);
        std::vector<SolvedSet> sets(lastSets.size());
        tbb::parallel_for(size_t(0), lastSets.size(), [&](size_t b) {
            const auto start = Clock::now();
            SolvedSet& s = sets[b];
            s.result.balls = lastSets[b];
            s.balls = gather(balls, lastSets[b]);
            s.weights.assign(lastSets[b].size(), 0.0);
            s.result.volume = s.result.target = solver.measure(withCarvers(s.balls, carversOf(s.balls, balls)));
            s.result.evaluations = 1;
            s.result.seconds = secondsSince(start);
        });
        lastTargets.assign(lastSets.size(), 0.0);
        lastVolumes.assign(lastSets.size(), 0.0);
        lastExponents.assign(lastSets.size(), 0.0);
        for (size_t b = 0; b < lastSets.size(); ++b)
            lastTargets[b] = lastVolumes[b] = sets[b].result.volume;
        return assemble(0, sets, std::vector<char>(balls.size(), 0));
    }

    // Step 2: the frame's centres; R and q carry over from the previous frame.
    std::vector<Ball> moveBalls(const std::vector<Ball>& placed, std::vector<char>& moving) const
    {
        moving = movingBalls(balls, placed);
        std::vector<Ball> now = balls;
        for (size_t i = 0; i < now.size(); ++i) {
            now[i].center = placed[i].center;
            now[i].axis = placed[i].axis; // a turning element's frame comes from its keys, as its centre
            now[i].rotation = placed[i].rotation;
        }
        return now;
    }

    // What each set of the union partition must keep: the previous sets' targets it contains (or their
    // reached volumes, for the paper's rule), and its known volume when it is one unchanged previous set.
    struct Targets {
        std::vector<double> target;
        std::vector<SetHistory> history;
    };

    Targets unionSetTargets(const Partition& unionSets, const std::vector<Ball>& now,
                            const std::vector<char>& moving) const
    {
        const std::vector<uint32_t> unionSetOf = setIndex(unionSets, balls.size());
        Targets t;
        t.target.assign(unionSets.size(), 0.0);
        t.history.assign(unionSets.size(), SetHistory{});
        std::vector<int> previousCount(unionSets.size(), 0);
        std::vector<int> previousIndex(unionSets.size(), -1);
        for (size_t b = 0; b < lastSets.size(); ++b) {
            const uint32_t u = unionSetOf[lastSets[b].front()];
            t.target[u] += options.target == TargetRule::Carried ? lastTargets[b] : lastVolumes[b];
            ++previousCount[u];
            previousIndex[u] = int(b);
        }
        // A previous set whose balls are all still in place, or all moved by one translation, kept its field up
        // to that motion, hence its volume: measuring it again on the fixed lattice would only see the
        // lattice's own error move.
        for (size_t u = 0; u < unionSets.size(); ++u) {
            if (previousCount[u] != 1)
                continue;
            const size_t b = size_t(previousIndex[u]);
            t.history[u].exponent = lastExponents[b];
            if (!anyMoving(unionSets[u], moving) || movedRigidly(unionSets[u], balls, now))
                t.history[u].known = &lastVolumes[b];
        }
        return t;
    }

    // Grown radii may join sets solved apart: join them and solve the joined set again from this frame's
    // balls. Each round lowers the number of sets, so this ends.
    void joinGrownSets(Partition& unionSets, std::vector<SolvedSet>& sets, const std::vector<Ball>& now,
                       const MetaballGraph& graph, const std::vector<char>& moving) const
    {
        for (;;) {
            const Partition grown = connectedComponents(withSolved(now, sets));
            if (refines(grown, unionSets, now.size()))
                return;
            const Partition joined = unionPartitions(unionSets, grown, now.size());
            const std::vector<uint32_t> joinedOf = setIndex(joined, now.size());
            std::vector<std::vector<size_t>> parts(joined.size());
            for (size_t u = 0; u < unionSets.size(); ++u)
                parts[joinedOf[unionSets[u].front()]].push_back(u);
            std::vector<SolvedSet> next(joined.size());
            std::vector<size_t> redo;
            for (size_t j = 0; j < joined.size(); ++j) {
                if (parts[j].size() == 1)
                    next[j] = std::move(sets[parts[j].front()]);
                else
                    redo.push_back(j);
            }
            tbb::parallel_for(size_t(0), redo.size(), [&](size_t r) {
                const size_t j = redo[r];
                SetResult before;
                for (size_t u : parts[j]) {
                    before.target += sets[u].result.target;
                    before.evaluations += sets[u].result.evaluations;
                    before.merges += sets[u].result.merges;
                    before.seconds += sets[u].result.seconds;
                }
                next[j] = solver.solve(joined[j], before.target, SetHistory{}, now, graph, moving);
                next[j].result.evaluations += before.evaluations;
                next[j].result.merges = before.merges + int(parts[j].size()) - 1;
                next[j].result.seconds += before.seconds;
            });
            unionSets = joined;
            sets = std::move(next);
        }
    }

    // The next frame's previous partition: the final graph's sets, each with its target. A set that came
    // apart (Sect. 4.1, Fig. 6a) leaves each of its new sets in which no ball moved its own measured volume, so
    // a still part stays still (Sect. 4.2); the rest of the set's target goes to the new sets that hold moving
    // balls, in proportion to their volumes, so the total target is unchanged.
    void carryTargets(const Partition& unionSets, std::vector<SolvedSet>& sets, const std::vector<char>& moving)
    {
        lastSets = connectedComponents(balls);
        lastTargets.assign(lastSets.size(), 0.0);
        lastVolumes.assign(lastSets.size(), 0.0);
        lastExponents.assign(lastSets.size(), 0.0);
        const std::vector<uint32_t> unionSetOf = setIndex(unionSets, balls.size());
        std::vector<std::vector<size_t>> setsIn(unionSets.size());
        for (size_t b = 0; b < lastSets.size(); ++b)
            setsIn[unionSetOf[lastSets[b].front()]].push_back(b);
        tbb::parallel_for(size_t(0), unionSets.size(), [&](size_t u) {
            SetResult& r = sets[u].result;
            if (setsIn[u].size() == 1) {
                lastTargets[setsIn[u].front()] = r.target;
                lastVolumes[setsIn[u].front()] = r.volume;
                lastExponents[setsIn[u].front()] = sets[u].exponent;
                return;
            }
            double still = 0, active = 0;
            for (size_t b : setsIn[u]) {
                lastVolumes[b] = solver.measure(
                    withCarvers(gather(balls, lastSets[b]), carversOf(gather(balls, lastSets[b]), balls)));
                ++r.evaluations;
                (anyMoving(lastSets[b], moving) ? active : still) += lastVolumes[b];
            }
            // With nothing left for the moving sets (a target below the still sets' volume), share it all.
            const bool split = active > 0 && r.target > still;
            const double rest = r.target - (split ? still : 0);
            const double share = split ? active : still + active;
            for (size_t b : setsIn[u]) {
                const bool keeps = split && !anyMoving(lastSets[b], moving);
                lastTargets[b] = keeps ? lastVolumes[b]
                                       : (share > 0 ? rest * lastVolumes[b] / share : rest / double(setsIn[u].size()));
            }
        });
    }

    // Steps 2 to 4 of one frame, from the balls placed at their new centres; the state is left as it was.
    struct Solved {
        std::vector<Ball> now;
        std::vector<char> moving;
        Partition unionSets;
        std::vector<SolvedSet> sets;
    };

    Solved solveFrame(const std::vector<Ball>& placed) const
    {
        Solved f;
        f.now = moveBalls(placed, f.moving);
        // Step 3: classify (Sect. 4.1) and take the union with the previous partition (Appendix).
        const MetaballGraph graph = buildMetaballGraph(f.now);
        f.unionSets = unionPartitions(lastSets, connectedComponents(graph), f.now.size());
        const Targets targets = unionSetTargets(f.unionSets, f.now, f.moving);
        // Step 4: solve every set; they share no ball, so they run side by side.
        f.sets.resize(f.unionSets.size());
        tbb::parallel_for(size_t(0), f.unionSets.size(), [&](size_t u) {
            f.sets[u] = solver.solve(f.unionSets[u], targets.target[u], targets.history[u], f.now, graph, f.moving);
        });
        joinGrownSets(f.unionSets, f.sets, f.now, graph, f.moving);
        return f;
    }

    FrameResult step()
    {
        const auto start = Clock::now();
        Solved solved = solveFrame(scene.ballsAtFrame(frame));
        balls = withSolved(solved.now, solved.sets);
        carryTargets(solved.unionSets, solved.sets, solved.moving);
        FrameResult f = assemble(frame, solved.sets, solved.moving);
        f.seconds = secondsSince(start);
        return f;
    }

    FrameResult trial(const std::vector<Ball>& placed) const
    {
        const auto start = Clock::now();
        Solved solved = solveFrame(placed);
        FrameResult f = assemble(frame, solved.sets, solved.moving);
        f.seconds = secondsSince(start);
        return f;
    }

    FrameResult assemble(int index, std::vector<SolvedSet>& sets, const std::vector<char>& moving) const
    {
        FrameResult f;
        f.frame = index;
        f.balls.resize(moving.size());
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
};

std::vector<Ball> adjustedBalls(const FrameResult& frame)
{
    std::vector<Ball> balls;
    balls.reserve(frame.balls.size());
    for (const BallResult& b : frame.balls)
        balls.push_back(b.ball);
    return balls;
}

std::vector<double> ballWeights(const FrameResult* frame)
{
    std::vector<double> weights;
    if (frame)
        for (const BallResult& b : frame->balls)
            weights.push_back(b.weight);
    return weights;
}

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

FrameResult PreservingAnimation::trial(const std::vector<Ball>& placed) const
{
    if (state_->frame == 0 || finished())
        throw std::logic_error("a trial frame needs a computed frame before it and a frame left");
    if (placed.size() != state_->balls.size())
        throw InputError("a trial frame of " + std::to_string(placed.size()) + " balls for an animation of " +
                         std::to_string(state_->balls.size()));
    return state_->trial(placed);
}

double PreservingAnimation::leafEdge() const
{
    return state_->solver.leafEdge();
}

double PreservingAnimation::latticeError() const
{
    return state_->latticeError;
}

double PreservingAnimation::solverTolerance() const
{
    return state_->solver.tolerance();
}

double PreservingAnimation::trueVolumeBound() const
{
    if (state_->options.eps > 0)
        return NAN;
    return solverTolerance() + 3 * state_->latticeError;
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
