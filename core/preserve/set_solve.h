#pragma once
#include "graph/metaball_graph.h"
#include "preserve/animation.h"
#include "preserve/set_volume.h"

#include <memory>
#include <vector>

namespace mv {

// The measure of a set under these options (leaf rule and budgets) on the eps lattice.
SetVolumeOptions volumeOptionsForSet(const PreserveOptions& options, double eps);

// A set after this frame's solve: its result, its weights and its balls with their new R and q.
struct SolvedSet {
    SetResult result;
    std::vector<double> weights; // aligned with result.balls
    std::vector<Ball> balls;     // the set's balls after the solve, aligned with result.balls
    double exponent = 0;         // dlog V / dlog s that its last solve saw (SolverOptions::volumeExponent); 0: none
};

// What the previous frame knew of a set that is one previous set: its volume when its field did not change
// but for a rigid motion (else null), and the volume exponent its last solve saw (0: none).
struct SetHistory {
    const double* known = nullptr;
    double exponent = 0;
};

// Measures and solves one set of an animation (paper Sect. 2 Step 4): the lattice, the weights of
// Sect. 4.2, and the search for mu.
class SetSolver {
public:
    SetSolver(const Kernel& kernel, double threshold, const PreserveOptions& options);

    // Chooses the lattice from frame 0 (or checks options.eps against the budget); returns frame 0's
    // estimated relative error on it (0 when eps was given).
    double chooseLattice(const std::vector<Ball>& frame0);
    double measure(const std::vector<Ball>& set) const;
    // Solves the set of balls ids of the frame's balls for the target, from what the previous frame knew of it.
    SolvedSet solve(const std::vector<uint32_t>& ids, double target, const SetHistory& history,
                    const std::vector<Ball>& frameBalls, const MetaballGraph& graph,
                    const std::vector<char>& moving) const;
    double leafEdge() const { return volume_.eps; }
    double tolerance() const { return tolerance_; }

private:
    bool reached(double v, double target) const;

    const Kernel& kernel_;
    double threshold_;
    const PreserveOptions& options_;
    double tolerance_; // the solver's share of the user's tolerance
    SetVolumeOptions volume_;
    // The blocks of every measurement so far: a set measured again after a few of its balls changed reuses
    // the rest (thread safe, so the sets measured side by side share it).
    std::unique_ptr<BlockCache> blocks_;
};

} // namespace mv
