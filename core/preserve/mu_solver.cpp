#include "preserve/mu_solver.h"

#include <algorithm>
#include <cmath>

namespace mv {

namespace {

struct Point {
    double mu = 0;
    double gap = 0; // V(mu) - target
};

class Search {
public:
    Search(const std::function<double(double)>& volumeAt, double target, double v0, const SolverOptions& o)
        : volumeAt_(volumeAt), target_(target), options_(o)
    {
        best_ = {0, v0 - target};
        bestVolume_ = v0;
    }

    Point eval(double mu)
    {
        ++evaluations_;
        const double v = volumeAt_(mu);
        const Point p{mu, v - target_};
        if (std::fabs(p.gap) < std::fabs(best_.gap)) {
            best_ = p;
            bestVolume_ = v;
        }
        return p;
    }

    bool reached(const Point& p) const { return std::fabs(p.gap) <= options_.tolerance * target_; }
    bool exhausted() const { return evaluations_ >= options_.maxEvaluations; }

    SolveResult result() const
    {
        SolveResult r;
        r.mu = best_.mu;
        r.volume = bestVolume_;
        r.evaluations = evaluations_;
        r.reached = reached(best_);
        return r;
    }

private:
    const std::function<double(double)>& volumeAt_;
    double target_;
    const SolverOptions& options_;
    Point best_;
    double bestVolume_ = 0;
    int evaluations_ = 0;
};

// Halves or regula-falsi steps inside a bracket lo.gap < 0 < hi.gap until the target is reached.
void refineBracket(Search& s, Point lo, Point hi, bool illinois)
{
    int keptLo = 0, keptHi = 0; // how often each end stayed in a row (Illinois halves its gap then)
    double gapLo = lo.gap, gapHi = hi.gap;
    while (!s.exhausted()) {
        double mu = 0.5 * (lo.mu + hi.mu);
        if (illinois) {
            const double falsi = lo.mu - gapLo * (hi.mu - lo.mu) / (gapHi - gapLo);
            // A step at the very end of the bracket gains nothing: bisect instead.
            const double margin = 1e-3 * (hi.mu - lo.mu);
            if (std::isfinite(falsi) && falsi > lo.mu + margin && falsi < hi.mu - margin)
                mu = falsi;
        }
        if (!(mu > lo.mu && mu < hi.mu))
            return; // the bracket is one floating-point step wide: the volume jumps there
        const Point p = s.eval(mu);
        if (s.reached(p))
            return;
        if (p.gap < 0) {
            lo = p;
            gapLo = p.gap;
            keptLo = 0;
            if (++keptHi >= 2)
                gapHi *= 0.5;
        } else {
            hi = p;
            gapHi = p.gap;
            keptHi = 0;
            if (++keptLo >= 2)
                gapLo *= 0.5;
        }
    }
}

SolveResult bisection(Search& s, Point zero, double muLo, double muHi, double step)
{
    // Bracket by doubling steps away from 0 toward the target, as far as the admissible range allows.
    Point inner = zero, outer = zero;
    const bool grow = zero.gap < 0;
    double mu = grow ? std::min(step, muHi) : std::max(-step, 0.5 * muLo);
    while (!s.exhausted()) {
        outer = s.eval(mu);
        if (s.reached(outer))
            return s.result();
        if ((outer.gap < 0) != grow)
            break;
        inner = outer;
        if (grow ? mu >= muHi : mu <= muLo)
            return s.result(); // unreachable within the admissible range
        mu = grow ? std::min(2 * mu, muHi) : std::max(0.5 * (mu + muLo), muLo);
    }
    if ((outer.gap < 0) == grow)
        return s.result();
    refineBracket(s, grow ? inner : outer, grow ? outer : inner, false);
    return s.result();
}

SolveResult illinois(Search& s, Point zero, double muLo, double muHi, double firstStep)
{
    Point previous = zero;
    double mu = std::clamp(firstStep, muLo, muHi);
    while (!s.exhausted()) {
        const Point p = s.eval(mu);
        if (s.reached(p))
            return s.result();
        if ((p.gap < 0) != (previous.gap < 0)) {
            refineBracket(s, p.gap < 0 ? p : previous, p.gap < 0 ? previous : p, true);
            return s.result();
        }
        // Same side: extrapolate the secant, at least 1.5 and at most 4 times the last step further.
        const double stepTaken = p.mu - previous.mu;
        double next = p.mu + 2 * stepTaken;
        const double slope = (p.gap - previous.gap) / stepTaken;
        if (slope > 0 && std::isfinite(slope)) {
            const double secant = p.mu - p.gap / slope;
            const double ratio = (secant - p.mu) / stepTaken;
            next = p.mu + std::clamp(ratio, 0.5, 4.0) * stepTaken;
        }
        next = std::clamp(next, muLo, muHi);
        if (next == p.mu)
            return s.result(); // at the end of the admissible range: unreachable
        previous = p;
        mu = next;
    }
    return s.result();
}

} // namespace

std::vector<Ball> scaledBalls(const std::vector<Ball>& balls, const std::vector<double>& weights, double mu,
                              Control control)
{
    std::vector<Ball> out = balls;
    for (size_t k = 0; k < out.size(); ++k) {
        if (out[k].isNegative())
            continue; // a carver keeps its R and q: mu restores the liquid, not the hole
        const double factor = 1 + weights[k] * mu;
        if (control != Control::Q)
            out[k].radius *= factor;
        if (control != Control::R)
            out[k].density *= factor;
    }
    return out;
}

SolveResult solveMu(const std::function<double(double mu)>& volumeAt, double target, double volumeAtZero,
                    const std::vector<double>& weights, const SolverOptions& options)
{
    Search s(volumeAt, target, volumeAtZero, options);
    const Point zero{0, volumeAtZero - target};
    const double wMax = weights.empty() ? 0 : *std::max_element(weights.begin(), weights.end());
    if (s.reached(zero) || !(wMax > 0) || !(target > 0))
        return s.result();
    const double muHi = (options.maxFactor - 1) / wMax;
    const double muLo = (1 / options.maxFactor - 1) / wMax;
    if (options.method == SolverMethod::Bisection)
        return bisection(s, zero, muLo, muHi, 0.25 / wMax);
    // The model: every ball's share of the volume alike, so mu spreads over the set as if each ball had the
    // mean weight 1 / n, and V grows as s^exponent with s = 1 + mu / n.
    double ratio = target / std::max(volumeAtZero, 1e-300 * target);
    const double exponent = options.volumeExponent > 0 ? options.volumeExponent : 3;
    double first = double(weights.size()) * (std::pow(ratio, 1 / exponent) - 1);
    if (!(volumeAtZero > 0))
        first = 0.25 / wMax;
    if (!(std::fabs(first) * wMax > 1e-9)) // a step too small to change the volume's estimate
        first = (zero.gap < 0 ? 1e-9 : -1e-9) / wMax;
    return illinois(s, zero, muLo, muHi, first);
}

} // namespace mv
