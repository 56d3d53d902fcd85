#include "volume/leaf_estimate.h"

#include <algorithm>
#include <cmath>

namespace mv {

namespace {

// Antiderivative P(t) of the area A(t) of the unit square below n1 x + n2 y = t, for 0 <= n1 <= n2.
// Each piece divides only by quantities that bound its own interval, so tiny n1 stays stable.
double squareAreaAntiderivative(double n1, double n2, double t)
{
    if (t <= 0)
        return 0;
    if (n2 <= 0) // both zero: A(t) = 1 for t > 0
        return t;
    if (t < n1)
        return t * t * t / (6 * n1 * n2);
    const double atN1 = n1 * n1 / (6 * n2);
    if (t < n2) {
        const double a = t - 0.5 * n1;
        return atN1 + (a * a - 0.25 * n1 * n1) / (2 * n2);
    }
    const double b = n2 - 0.5 * n1;
    const double atN2 = atN1 + (b * b - 0.25 * n1 * n1) / (2 * n2);
    const double n12 = n1 + n2;
    if (t < n12) {
        const double rest = n12 - t; // in [0, n1]
        return atN2 + (t - n2) - (n1 * n1 * n1 - rest * rest * rest) / (6 * n1 * n2);
    }
    const double atN12 = atN2 + n1 - n1 * n1 / (6 * n2);
    return atN12 + (t - n12);
}

} // namespace

double cubeHalfspaceFraction(Vec3 n, double alpha)
{
    // Reflect axes so that every n_i >= 0 (u_i -> 1 - u_i moves n_i into alpha).
    for (int a = 0; a < 3; ++a)
        if (n[a] < 0) {
            alpha -= n[a];
            n[a] = -n[a];
        }
    const double sum = n.sum();
    if (!(sum > 0))
        return alpha > 0 ? 1.0 : 0.0;
    n /= sum;
    alpha /= sum;
    if (alpha <= 0)
        return 0;
    if (alpha >= 1)
        return 1;
    std::sort(n.data(), n.data() + 3);
    // Volume = (1 / n3) * integral over t in [alpha - n3, alpha] of the square's area A(t); n3 >= 1/3.
    const double n1 = n[0], n2 = n[1], n3 = n[2];
    const double v = (squareAreaAntiderivative(n1, n2, alpha) - squareAreaAntiderivative(n1, n2, alpha - n3)) / n3;
    return std::clamp(v, 0.0, 1.0);
}

double leafFraction(const Field& field, const Box& cell, const uint32_t* ids, size_t count, LeafRule rule)
{
    if (rule == LeafRule::Half)
        return 0.5;
    const Vec3 c = cell.center();
    const FieldSample s = field.sampleOver(c, ids, count);
    // In cell coordinates u in [0,1]^3, the model F(c) + h * g . (u - 1/2) > 0 reads n . u < alpha.
    const Vec3 h = cell.size();
    const Vec3 n = -(h.array() * s.gradient.array()).matrix();
    const double alpha = s.value - 0.5 * (h.array() * s.gradient.array()).sum();
    return cubeHalfspaceFraction(n, alpha);
}

const char* toString(LeafRule rule)
{
    return rule == LeafRule::Half ? "half" : "linear";
}

} // namespace mv
