#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace mv {

// Closed interval [lo, hi].
struct Range {
    double lo = 0;
    double hi = 0;
};

// The balls as the inner loops read them: one array per quantity, indexed by ball id.
struct BallView {
    const double* x;
    const double* y;
    const double* z;
    const double* invRadiusSq; // 1 / R^2
    const double* density;     // q
    const double* radiusSq;    // R^2
    // Capsules' half-axes a and 1 / |a|^2 (0 for a point ball). All null when no ball is a capsule; set, they
    // need the kernel's withCapsules() loops.
    const double* ax = nullptr;
    const double* ay = nullptr;
    const double* az = nullptr;
    const double* invAxisSq = nullptr;
    // Every element's ElementFrame (9 entries of M, row-major, then 3 half sizes each). Null unless some element
    // is a plane, ellipsoid or cube or is negative; set, they need the kernel's withElements() loops.
    const double* frame = nullptr;
    const double* half = nullptr;
};

// sum q f over some balls, near a box: value, gradient and Hessian (xx, yy, zz, xy, xz, yz) at a point p,
// and an entrywise enclosure of the Hessian over the box, from each ball's exact ranges of g and dg/du over
// its [u_min, u_max] on the box and interval products of the offsets. magnitude[e] sums the balls' largest
// |term| of entry e's range, which bounds the rounding of the sums.
struct TermSums {
    double value = 0;
    double gradient[3] = {};
    double hessian[6] = {};
    Range hessianRange[6] = {};
    double magnitude[6] = {};
    // The balls whose [u_min, u_max] on the box holds 1 or one of the kernel's joins, where f'' jumps: their
    // terms keep [H] wide however small the box is.
    uint32_t kinks = 0;
};

// A metaball density function f(s), s = r / R (paper Sect. 2, Fig. 1): f(0) = 1, f(1) = 0,
// f'(0) = f'(1) = 0, decreasing on [0, 1] and 0 for s >= 1. The hot paths take u = s^2, which
// saves a square root per ball. Adding a kernel is one file with a subclass, listed in kernel_registry.cpp.
class Kernel {
public:
    virtual ~Kernel() = default;
    virtual const char* name() const = 0;

    // f at u = s^2; 0 for u >= 1.
    virtual double valueAtU(double u) const = 0;
    // sum_k q[k] f(u[k]): the subdivision's inner loop, one virtual call per cell instead of one per ball.
    // The same sum, and factor[k] = q[k] * gradientFactorAtU(u[k]) for the gradient.
    virtual double weightedSampleAtU(const double* u, const double* q, size_t n, double* factor) const = 0;
    // Sect. 3.2 over the box [lo, hi] for the balls ids[0..n): sum of q f at each ball's farthest point (lb)
    // and nearest point (ub). One virtual call per cell, with f inlined in the loop over balls.
    virtual Range tightSum(const double lo[3], const double hi[3], const BallView& balls, const uint32_t* ids,
                           size_t n) const = 0;
    // tightSum for the eight octants of the box [lo, hi] split at mid, in one pass over the balls: octant o
    // (x half o & 1, y half (o >> 1) & 1, z half o >> 2) gets out[o] and meets[o], the number of balls whose
    // influence sphere meets it; the others are skipped, exactly as culling would drop them.
    virtual void tightSumOctants(const double lo[3], const double mid[3], const double hi[3], const BallView& balls,
                                 const uint32_t* ids, size_t n, Range out[8], uint32_t meets[8]) const = 0;
    // sum q f and its gradient at p over the balls ids[0..n).
    virtual double sampleSum(const double p[3], const BallView& balls, const uint32_t* ids, size_t n,
                             double gradient[3]) const = 0;
    // sampleSum with the Hessian too, as xx, yy, zz, xy, xz, yz: the quadratic leaf rule's model of F.
    virtual double sampleSecondOrderSum(const double p[3], const BallView& balls, const uint32_t* ids, size_t n,
                                        double gradient[3], double hessian[6]) const = 0;
    // f'(s) / s at u = s^2 (finite at 0 for a C1 kernel with f'(0) = 0); 0 for u >= 1.
    // The gradient of q f(|p - c| / R) is q * gradientFactorAtU(u) * (p - c) / R^2.
    virtual double gradientFactorAtU(double u) const = 0;
    // d/du of gradientFactorAtU. With d = p - c, the Hessian of q f(|d| / R) is
    // q / R^2 * (gradientFactorAtU(u) I + 2 / R^2 * gradientFactorSlopeAtU(u) d d^T).
    virtual double gradientFactorSlopeAtU(double u) const = 0;
    // The natural interval extension of the formula (Sect. 3.1) over u in [uLo, uHi]: valid, often loose.
    virtual Range naturalRangeOverU(double uLo, double uHi) const = 0;
    // Exact ranges of gradientFactorAtU and of gradientFactorSlopeAtU over u in [uLo, uHi] (both 0 for u >= 1).
    virtual void factorRangesOverU(double uLo, double uHi, Range& factor, Range& slope) const = 0;
    // The sums over the balls ids[0..n) that the certified bounds build their Taylor model from (TermSums),
    // for p in the box [lo, hi].
    virtual void termSums(const double p[3], const double lo[3], const double hi[3], const BallView& balls,
                          const uint32_t* ids, size_t n, TermSums& out) const = 0;

    // This kernel for fields with capsules (BallView::ax set): the same f, with loops over the distance to
    // each ball's segment. Field picks it when some ball has an axis; it is its own withCapsules().
    virtual const Kernel& withCapsules() const = 0;
    // This kernel for fields with Blender's other element types or negative elements (BallView::frame set):
    // the same f over each element's distance in its own frame, with signed ranges.
    virtual const Kernel& withElements() const = 0;

    double value(double s) const { return s >= 1 ? 0.0 : valueAtU(s * s); }
    double derivative(double s) const { return s >= 1 ? 0.0 : gradientFactorAtU(s * s) * s; }
    // s0 in [0, 1] with f(s0) = level, for 0 < level < 1; the radius of one ball alone is s0 R
    // at level = T0 / q. The default bisects; kernels with a closed form override it.
    virtual double radiusAtLevel(double level) const;
};

// The kernel with this name, or nullptr.
const Kernel* findKernel(const std::string& name);
// The kernel with this name; throws InputError when there is none.
const Kernel& kernelByName(const std::string& name);
// Every kernel's name, in the registry's order: for menus and option checks.
std::vector<std::string> kernelNameList();
// "murakami, wyvill, nishimura, blender": for messages and --help.
std::string kernelNames();

} // namespace mv
