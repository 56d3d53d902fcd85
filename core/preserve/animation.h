#pragma once
#include "graph/metaball_graph.h"
#include "graph/weights.h"
#include "preserve/mu_solver.h"
#include "preserve/set_volume.h"
#include "scene/scene.h"

#include <functional>
#include <memory>
#include <vector>

namespace mv {

// What a set must keep from one frame to the next (docs/method.md, "Targets").
enum class TargetRule {
    Carried,  // the targets are carried forward: a union set's target is the sum of the previous sets'
              // targets, split among new sets in proportion to their measured volumes. Errors do not pile up.
    Measured, // the paper's V(t-1): the volume the previous sets reached with their t-1 parameters
};

template <>
struct EnumNames<TargetRule> {
    static constexpr std::array names = {std::pair{TargetRule::Carried, "carried"},
                                         std::pair{TargetRule::Measured, "measured"}};
};

struct PreserveOptions {
    PreserveMode mode = PreserveMode::Global;
    WeightScheme localWeights = WeightScheme::Walks; // local mode's duties; global mode uses Equal
    std::vector<double> coefficients{4, 4, 2, 1};    // c_0, c_1, ... (local mode)
    SolverOptions solver;                            // method and control; solver.tolerance is the user's
                                                     // tolerance tau on the true volume (see below)
    TargetRule target = TargetRule::Carried;
    double eps = 0;             // lattice leaf edge (scene units); 0: chosen at frame 0 from latticeRelError
    double latticeRelError = 0; // frame 0's whole scene is refined until its estimated relative error is at
                                // most this, and that leaf edge stays for every frame; 0: tau / 6
    LeafRule measureLeaf = LeafRule::Quadratic; // the sets' measure (SetVolumeOptions::leaf); the window's drag
                                                // preview takes the cheaper linear rule
    int frames = 0;                             // frames to run; 0: the scene's animation.frames
    uint64_t cellBudget = kDefaultCellBudget;   // per volume measurement
    WorkMeter* meter = nullptr;                 // the whole run's kernel terms, every measurement's; nullptr: unmetered
};

// How the tolerance tau on the true volume is shared. The solver stops within tau / 2 of the target in the
// lattice's measure, and the lattice is chosen so that error control estimates frame 0's error at tau / 6,
// which bounds one lattice's error by about tau / 4 (the estimate covers the spread of two lattices). A
// set's true volume then stays within 3 tau / 4 of its target, whose own error is the measure's at frame 0:
// within tau of the true volume the animation started with.
constexpr double kSolverShareOfTolerance = 0.5;
constexpr double kLatticeShareOfTolerance = 1.0 / 6.0;

// The scene's preserve block over the program's defaults.
PreserveOptions preserveOptionsOf(const Scene& scene);

struct BallResult {
    Ball ball;           // centre, R and q after this frame's adjustment
    double weight = 0;   // w_k in its set's solve; 0 where the set was not solved
    uint32_t set = 0;    // index into FrameResult::sets
    bool moving = false; // centre changed since the previous frame
};

struct SetResult {
    std::vector<uint32_t> balls; // a set of the frame's union partition (after merges), sorted
    double target = 0;           // the volume the set must keep
    double volume = 0;           // reached
    double mu = 0;
    int evaluations = 0; // volume measurements spent on the set this frame
    double seconds = 0;
    bool solved = false; // mu was searched for
    bool reached = true; // |volume - target| <= tolerance * target
    int merges = 0;      // sets solved apart and joined by their grown radii, then solved again

    double relativeError() const { return target > 0 ? (volume - target) / target : 0.0; }
};

// One frame, complete: a view or a writer shows it without recomputing.
struct FrameResult {
    int frame = 0;
    std::vector<BallResult> balls;
    std::vector<SetResult> sets;
    double totalTarget = 0; // sum of the sets' targets
    double totalVolume = 0; // sum of the sets' volumes
    int evaluations = 0;
    double seconds = 0; // wall time of the frame's stepping (graph, union, weights, solves)
};

// A frame's balls as adjusted (centre, R and q), and each ball's weight (empty for no frame), in ball order.
std::vector<Ball> adjustedBalls(const FrameResult& frame);
std::vector<double> ballWeights(const FrameResult* frame);

// Steps a scene's animation with volume preservation (paper Sect. 2 Steps 2 to 4): each frame moves the balls
// along their tracks, classifies them (Sect. 4.1), unites the partition with the previous one (Appendix),
// weighs (Sect. 4.2) and solves mu per set; then re-classifies and, where grown radii joined sets that were
// solved apart, solves the joined set again.
class PreservingAnimation {
public:
    PreservingAnimation(const Scene& scene, PreserveOptions options);
    ~PreservingAnimation();
    PreservingAnimation(const PreservingAnimation&) = delete;
    PreservingAnimation& operator=(const PreservingAnimation&) = delete;

    int frames() const;
    bool finished() const;
    // Computes the next frame (frame 0 first); throws std::logic_error when finished.
    FrameResult next();
    // The next frame as it would be with the balls at placed's centres instead of its tracks', without
    // advancing: what a drag re-solves at every mouse move, the frame before it measured once. Throws
    // std::logic_error before frame 0 or when finished, InputError when placed has another length.
    FrameResult trial(const std::vector<Ball>& placed) const;
    // The lattice's leaf edge (chosen at frame 0 when options.eps is 0).
    double leafEdge() const;
    // Estimated relative error of the lattice volume of the whole frame 0 (0 when eps was given).
    double latticeError() const;
    // The relative gap to the target the solver accepts: tau / 2.
    double solverTolerance() const;
    // The relative distance from its target within which each set's true volume stays: the solver's gap
    // plus three times frame 0's estimated lattice error (one lattice's error, up to 1.5 times the two-lattice
    // estimate, at frame 0 and again at the frame). At most tau with the default lattice; NaN when eps was
    // given, since nothing then estimates the lattice's error.
    double trueVolumeBound() const;
    const PreserveOptions& options() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

// Runs every frame; onFrame (may be empty) hears each frame as it is done, e.g. to write a mesh of its balls.
std::vector<FrameResult> runAnimation(const Scene& scene, const PreserveOptions& options,
                                      const std::function<void(const FrameResult&)>& onFrame = {});

} // namespace mv
