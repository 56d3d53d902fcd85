#include "volume/leaf_estimate.h"

#include "volume/certified_fraction.h"

#include <algorithm>
#include <array>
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

// Unit vectors t1, t2 with (n, t1, t2) orthonormal, for unit n, without a division by a small number
// (Duff et al., "Building an orthonormal basis, revisited", JCGT 2017).
void planeBasis(const Vec3& n, Vec3& t1, Vec3& t2)
{
    const double sign = std::copysign(1.0, n.z());
    const double a = -1 / (sign + n.z());
    const double b = n.x() * n.y() * a;
    t1 = Vec3(1 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
    t2 = Vec3(b, sign + n.y() * n.y() * a, -n.y());
}

// The cube's twelve edges: edge 4 a + k runs along axis a, from the corner whose other two coordinates
// are given by the two bits of k; corner c has x_i = +half_i where bit i of c is set.
constexpr int kEdgeStart[12] = {0, 2, 4, 6, 0, 1, 4, 5, 0, 1, 2, 3};
constexpr int kEdgeAxis[12] = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2};
// The four edges of each face: face 2 a + side lies at x_a = (side ? +half_a : -half_a).
constexpr int kFaceEdges[6][4] = {{4, 6, 8, 10},  {5, 7, 9, 11}, {0, 2, 9, 8},
                                  {1, 3, 11, 10}, {0, 1, 5, 4},  {2, 3, 7, 6}};

} // namespace

double planeSectionQuadraticIntegral(double a, const Vec3& g, const Eigen::Matrix3d& hessian, const Vec3& half)
{
    const double gg = g.squaredNorm();
    if (!(gg > 0) || a * a >= gg * half.squaredNorm())
        return 0; // the plane misses the ball that holds the cube
    const Vec3 n = g / std::sqrt(gg);
    Vec3 t1, t2;
    planeBasis(n, t1, t2);
    // Where the plane a + g . x = 0 crosses each edge, in plane coordinates (s, t) = (x . t1, x . t2).
    double w[8], cs[8], ct[8];
    for (int c = 0; c < 8; ++c) {
        const double x = c & 1 ? half.x() : -half.x(), y = c & 2 ? half.y() : -half.y(),
                     z = c & 4 ? half.z() : -half.z();
        w[c] = a + g.x() * x + g.y() * y + g.z() * z;
        cs[c] = t1.x() * x + t1.y() * y + t1.z() * z;
        ct[c] = t2.x() * x + t2.y() * y + t2.z() * z;
    }
    bool crossed[12];
    double ps[12], pt[12];
    for (int e = 0; e < 12; ++e) {
        const int c0 = kEdgeStart[e], c1 = c0 | (1 << kEdgeAxis[e]);
        crossed[e] = (w[c0] > 0) != (w[c1] > 0);
        if (crossed[e]) {
            const double lambda = w[c0] / (w[c0] - w[c1]);
            ps[e] = cs[c0] + lambda * (cs[c1] - cs[c0]);
            pt[e] = ct[c0] + lambda * (ct[c1] - ct[c0]);
        }
    }
    // The section's boundary is one segment per face the plane crosses (a linear function changes sign on
    // a square's boundary zero or two times). Green's theorem turns the polygon's moments up to order 2 into
    // sums over those segments, each taken with the polygon on its left: the direction n x m for the face's
    // outward normal m.
    double area = 0, ms = 0, mt = 0, mss = 0, mtt = 0, mst = 0;
    for (int f = 0; f < 6; ++f) {
        int ends[2], found = 0;
        for (int k = 0; k < 4 && found < 2; ++k)
            if (crossed[kFaceEdges[f][k]])
                ends[found++] = kFaceEdges[f][k];
        if (found < 2)
            continue;
        const int axis = f / 2;
        const double m = f & 1 ? 1.0 : -1.0;
        // With (t1, t2, n) right-handed, n x m in plane coordinates is (-m t2_axis, m t1_axis).
        const double ds = ps[ends[1]] - ps[ends[0]], dt = pt[ends[1]] - pt[ends[0]];
        const bool forward = m * (dt * t1[axis] - ds * t2[axis]) >= 0;
        const int from = forward ? ends[0] : ends[1], to = forward ? ends[1] : ends[0];
        const double s0 = ps[from], t0 = pt[from], s1 = ps[to], t1e = pt[to];
        const double cross = s0 * t1e - s1 * t0;
        area += cross;
        ms += (s0 + s1) * cross;
        mt += (t0 + t1e) * cross;
        mss += (s0 * s0 + s0 * s1 + s1 * s1) * cross;
        mtt += (t0 * t0 + t0 * t1e + t1e * t1e) * cross;
        mst += (s0 * t1e + 2 * s0 * t0 + 2 * s1 * t1e + s1 * t0) * cross;
    }
    area /= 2;
    ms /= 6;
    mt /= 6;
    mss /= 12;
    mtt /= 12;
    mst /= 24;
    // x = foot + s t1 + t t2 on the plane, so (1/2) x^T H x is a quadratic in (s, t).
    const Vec3 foot = (-a / gg) * g;
    const Vec3 hFoot = hessian * foot, h1 = hessian * t1, h2 = hessian * t2;
    return 0.5 * foot.dot(hFoot) * area + t1.dot(hFoot) * ms + t2.dot(hFoot) * mt + 0.5 * t1.dot(h1) * mss +
           t1.dot(h2) * mst + 0.5 * t2.dot(h2) * mtt;
}

namespace {

// Fractions of the unit cube where n . u < alpha, for several alpha and one n: the reflection, scaling and
// sort are shared.
template <size_t K>
std::array<double, K> cubeHalfspaceFractions(Vec3 n, std::array<double, K> alpha)
{
    // Reflect axes so that every n_i >= 0 (u_i -> 1 - u_i moves n_i into alpha).
    double shift = 0;
    for (int a = 0; a < 3; ++a)
        if (n[a] < 0) {
            shift -= n[a];
            n[a] = -n[a];
        }
    const double sum = n.sum();
    std::array<double, K> out{};
    if (!(sum > 0)) {
        for (size_t k = 0; k < K; ++k)
            out[k] = alpha[k] + shift > 0 ? 1.0 : 0.0;
        return out;
    }
    n /= sum;
    std::sort(n.data(), n.data() + 3);
    // Volume = (1 / n3) * integral over t in [alpha - n3, alpha] of the square's area A(t); n3 >= 1/3.
    const double n1 = n[0], n2 = n[1], n3 = n[2];
    for (size_t k = 0; k < K; ++k) {
        const double a = (alpha[k] + shift) / sum;
        if (a <= 0)
            out[k] = 0;
        else if (a >= 1)
            out[k] = 1;
        else
            out[k] = std::clamp((squareAreaAntiderivative(n1, n2, a) - squareAreaAntiderivative(n1, n2, a - n3)) / n3,
                                0.0, 1.0);
    }
    return out;
}

// In cell coordinates u in [0,1]^3, value + edge * gradient . (u - 1/2) > 0 reads n . u < alpha.
template <size_t K>
std::array<double, K> planeCutFractions(std::array<double, K> value, const Vec3& gradient, const Vec3& edge)
{
    const Vec3 n = -(edge.array() * gradient.array()).matrix();
    const double centre = 0.5 * (edge.array() * gradient.array()).sum();
    for (double& v : value)
        v -= centre;
    return cubeHalfspaceFractions(n, value);
}

} // namespace

double cubeHalfspaceFraction(Vec3 n, double alpha)
{
    return cubeHalfspaceFractions<1>(n, {alpha})[0];
}

double planeCutFraction(double value, const Vec3& gradient, const Vec3& edge)
{
    return planeCutFractions<1>({value}, gradient, edge)[0];
}

Range planeCutRange(double low, double high, const Vec3& gradient, const Vec3& edge)
{
    const std::array<double, 2> cut = planeCutFractions<2>({low, high}, gradient, edge);
    return {cut[0], cut[1]};
}

namespace {

// The volume of {F > 0} moves by the integral of dF / |grad F| over the surface when F moves by dF; with dF
// the quadratic term, that removes the linear rule's h^2 error term. It is computed in units of the cell's
// half edge L (g -> g L, H -> H L^2), so that scenes of any scale stay in range.
double quadraticFraction(const SecondOrderSample& s, const Vec3& edge)
{
    const double linear = planeCutFraction(s.value, s.gradient, edge);
    if (linear <= 0 || linear >= 1)
        return linear; // the plane misses the cell: no section, no change to first order
    const double unit = 0.5 * edge.maxCoeff();
    const Vec3 g = s.gradient * unit;
    const double gradNorm = g.norm();
    if (!(gradNorm > 0) || !std::isfinite(gradNorm))
        return linear;
    const Vec3 half = (0.5 / unit) * edge;
    const double integral = planeSectionQuadraticIntegral(s.value, g, s.hessian * (unit * unit), half);
    const double change = integral / (gradNorm * (2 * half).prod());
    if (!std::isfinite(change))
        return linear;
    return std::clamp(linear + change, 0.0, 1.0);
}

} // namespace

LeafEstimate evaluateLeaf(const Field& field, const Box& cell, const uint32_t* ids, size_t count, LeafRule rule,
                          const RoundingBound* rounding, const BoxRefinement& refinement)
{
    LeafEstimate out;
    const Vec3 c = cell.center();
    const Vec3 edge = cell.size();
    if (rule == LeafRule::Quadratic) {
        out.fraction = quadraticFraction(field.secondOrderOver(c, ids, count), edge);
    } else if (rule == LeafRule::Linear) {
        const FieldSample s = field.sampleOver(c, ids, count);
        out.fraction = planeCutFraction(s.value, s.gradient, edge);
    }
    if (!rounding)
        return out;
    out.certified = certifiedFraction(field, cell, ids, count, *rounding, refinement, &out.certifiedBoxes);
    if (rule != LeafRule::Half)
        out.fraction = std::clamp(out.fraction, out.certified.lo, out.certified.hi);
    return out;
}

double leafFraction(const Field& field, const Box& cell, const uint32_t* ids, size_t count, LeafRule rule)
{
    return evaluateLeaf(field, cell, ids, count, rule, nullptr).fraction;
}

int convergenceOrder(LeafRule rule)
{
    switch (rule) {
    case LeafRule::Half: return 1;
    case LeafRule::Linear: return 2;
    case LeafRule::Quadratic: return 3;
    }
    return 1;
}

} // namespace mv
