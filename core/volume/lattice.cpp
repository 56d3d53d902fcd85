#include "volume/lattice.h"

#include "error.h"
#include "number_text.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <string>

namespace mv {

namespace {

double fraction(double x)
{
    return x - std::floor(x);
}

} // namespace

double exactLatticeEdge(double edge)
{
    int exponent = 0;
    const double mantissa = std::frexp(edge, &exponent);
    return std::ldexp(std::ceil(std::ldexp(mantissa, 12)), exponent - 12);
}

LatticePlacement paperPlacement()
{
    LatticePlacement p;
    p.centred = true;
    return p;
}

LatticePlacement generalPlacement(int k)
{
    // Axis, angle and shift from fractional parts of irrational numbers: placement k is the k-th step of
    // each sequence. These constants keep every placement at least 36 degrees from each of the cube's 24
    // rotational symmetries and the placements at least 31 degrees apart (lattice_test checks it).
    const double kk = double(k);
    const Vec3 axis(fraction(std::sqrt(2.0) + kk * std::sqrt(17.0)) - 0.5,
                    fraction(std::sqrt(3.0) + kk * std::numbers::pi) - 0.5,
                    fraction(std::sqrt(5.0) + kk * std::numbers::e) - 0.5);
    const double angle = fraction(0.6 + kk * std::numbers::phi) + 0.55;
    LatticePlacement p;
    p.axes = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
    p.shift = Vec3(fraction(std::sqrt(2.0) * (kk + 1)), fraction(std::sqrt(3.0) * (kk + 1)),
                   fraction(std::sqrt(5.0) * (kk + 1)));
    return p;
}

LatticeBasis latticeBasis(const std::vector<Ball>& balls, const LatticePlacement& placement, double eps, int& depth,
                          int maxDepth)
{
    // depth is the request on entry for a depth run, the levels the eps lattice needs on return.
    LatticeBasis basis;
    basis.axes = placement.axes;
    if (balls.empty()) {
        depth = 0;
        return basis;
    }
    // Bounds of the influence spheres along the lattice's axes, relative to the anchor.
    basis.anchor = eps > 0 ? Vec3::Zero() : balls.front().center;
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (const Ball& b : balls) {
        const Vec3 c = placement.axes.transpose() * (b.center - basis.anchor);
        // A capsule's segment box, turned: |a| along every lattice axis would do, the turned a is tighter.
        // Another element type's sphere about its centre holds its region.
        const Vec3 reach = b.shape != Shape::Ball
                               ? Vec3(Vec3::Constant(b.reach()))
                               : Vec3((placement.axes.transpose() * b.axis).cwiseAbs() + Vec3::Constant(b.radius));
        lo = lo.cwiseMin(c - reach);
        hi = hi.cwiseMax(c + reach);
    }
    // One rounding of each coordinate on the way: widen by a few units in the last place.
    const Vec3 pad = 4 * std::numeric_limits<double>::epsilon() * lo.cwiseAbs().cwiseMax(hi.cwiseAbs());
    lo -= pad;
    hi += pad;
    const double extent = (hi - lo).maxCoeff();
    if (eps > 0) {
        const double asked = eps;
        eps = exactLatticeEdge(eps);
        // Corners at (i + shift) eps: one grid of space for every set and frame, so an unchanged set keeps its
        // cells and the measure moves continuously with the balls.
        const double grid = std::ldexp(1.0, placement.rootGrid);
        const Vec3 index = ((lo / eps - placement.shift) / grid).array().floor().matrix() * grid;
        basis.rootLo = (index + placement.shift) * eps;
        const double need = (hi - basis.rootLo).maxCoeff();
        for (int d = 0; d <= maxDepth && basis.rootLo.allFinite() && std::isfinite(need); ++d) {
            const double edge = std::ldexp(eps, d);
            if (edge >= need) {
                depth = d;
                basis.rootEdge = edge;
                return basis;
            }
        }
        throw InputError("eps " + human(asked) + " is too small for the scene: it would need more than " +
                         std::to_string(maxDepth) + " levels");
    }
    if (placement.centred) {
        basis.rootEdge = exactLatticeEdge(extent);
        basis.rootLo = 0.5 * (lo + hi) - Vec3::Constant(0.5 * basis.rootEdge);
    } else {
        basis.rootEdge = exactLatticeEdge(extent * (1 + kLatticeMargin));
        basis.rootLo = lo - placement.shift * (basis.rootEdge - extent);
    }
    return basis;
}

std::vector<Ball> ballsInLattice(const std::vector<Ball>& balls, const LatticeBasis& basis)
{
    std::vector<Ball> out = balls;
    for (Ball& b : out) {
        b.center = basis.toLocal(b.center);
        b.axis = basis.axes.transpose() * b.axis;
        b.rotation = Eigen::Quaterniond(Eigen::Matrix3d(basis.axes.transpose())) * b.rotation;
    }
    return out;
}

} // namespace mv
