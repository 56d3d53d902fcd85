#pragma once
#include "scene/scene.h"

#include <functional>
#include <vector>

namespace mv {

// Which parameters mu scales (paper Sect. 2 Step 4): both, or one alone for the ablation.
enum class Control {
    RQ, // R_k <- (1 + w_k mu) R_k and q_k <- (1 + w_k mu) q_k: the paper's choice
    Q,  // q alone (Murta and Miller): cannot grow a surface past the influence spheres
    R,  // R alone
};

enum class SolverMethod {
    Bisection, // the paper's "binary search": bracket by doubling steps, then halve
    Illinois,  // a model-based first step, secant steps until a bracket, then Illinois regula falsi in it
};

template <>
struct EnumNames<Control> {
    static constexpr std::array names = {std::pair{Control::RQ, "rq"}, std::pair{Control::Q, "q"},
                                         std::pair{Control::R, "r"}};
};

template <>
struct EnumNames<SolverMethod> {
    static constexpr std::array names = {std::pair{SolverMethod::Illinois, "illinois"},
                                         std::pair{SolverMethod::Bisection, "bisection"}};
};

struct SolverOptions {
    SolverMethod method = SolverMethod::Illinois;
    Control control = Control::RQ;
    double tolerance = 1e-4; // stop when |V - target| <= tolerance * target
    int maxEvaluations = 60; // volume evaluations per solve, the one at mu = 0 not counted
    double maxFactor = 100;  // 1 + w mu stays within [1 / maxFactor, maxFactor] for the heaviest ball
    // dlog V / dlog s when every ball's scaled parameters grow by s: the model behind the first step of
    // Illinois (3 for R alone; the animation passes a kernel-based value). Bisection ignores it.
    double volumeExponent = 3;
};

struct SolveResult {
    double mu = 0;       // the best mu found: the target's when reached, else the smallest gap's
    double volume = 0;   // V(mu)
    int evaluations = 0; // volume evaluations made by the solver
    bool reached = false;
};

// The balls with scaled parameters; weights aligned with balls.
std::vector<Ball> scaledBalls(const std::vector<Ball>& balls, const std::vector<double>& weights, double mu,
                              Control control);

// Finds mu with |V(mu) - target| <= tolerance * target, V increasing in mu (w >= 0: F grows pointwise).
// volumeAtZero is V(0), known to the caller. volumeAt evaluates V; weights bound the admissible mu.
SolveResult solveMu(const std::function<double(double mu)>& volumeAt, double target, double volumeAtZero,
                    const std::vector<double>& weights, const SolverOptions& options);

} // namespace mv
