#pragma once
#include "enum_names.h"
#include "field/field.h"
#include "volume/certified_fraction.h"
#include "volume/rounding_bound.h"

namespace mv {

// What an undetermined cell at the finest level contributes to the estimate.
enum class LeafRule {
    Half,   // the paper's rule (Sect. 3): half the cell's volume
    Linear, // the exact volume of the cell cut by the plane of F's linear model at the cell's centre
    // Linear, plus the first-order change of that volume under the quadratic term of F's Taylor model:
    // the integral of (1/2) x^T H x / |grad F| over the plane's section of the cell
    Quadratic,
};

template <>
struct EnumNames<LeafRule> {
    static constexpr std::array names = {std::pair{LeafRule::Quadratic, "quadratic"},
                                         std::pair{LeafRule::Linear, "linear"}, std::pair{LeafRule::Half, "half"}};
};

// The order p of the rule's error c h^p once cells resolve the surface (half 1, linear 2, quadratic 3): the
// error shrinks by 2^p per level, which error control and the solver's extrapolation rely on.
int convergenceOrder(LeafRule rule);

// Fraction of the unit cube [0,1]^3 where n . u < alpha. Exact, and stable when some n_i are 0 or tiny.
double cubeHalfspaceFraction(Vec3 n, double alpha);

// Integral of (1/2) x^T H x over the polygon where the plane a + g . x = 0 cuts the box |x_i| <= half_i
// (x from the box's centre); 0 when the plane misses the box. Exact: the polygon's fan triangles are
// integrated by their edge midpoints, a rule exact for quadratics.
double planeSectionQuadraticIntegral(double a, const Vec3& g, const Eigen::Matrix3d& hessian, const Vec3& half);

// Fraction of a cell of the given edges where value + gradient . x > 0, x from the cell's centre: the exact
// plane cut.
double planeCutFraction(double value, const Vec3& gradient, const Vec3& edge);
// planeCutFraction at two values, low <= high, sharing the work that depends on the gradient only.
Range planeCutRange(double low, double high, const Vec3& gradient, const Vec3& edge);

// What a finest undetermined cell contributes: the rule's fraction of the cell counted as liquid and, when
// certified, an interval that provably holds the true fraction (certified_fraction.h). The linear and
// quadratic fractions are kept inside that interval; the half rule's is the paper's, wherever it falls.
struct LeafEstimate {
    double fraction = 0.5;
    Range certified{0, 1};
    uint32_t certifiedBoxes = 0; // the boxes certifying took a Hessian enclosure over (1 unless split)
};

// ids are the balls that meet the cell (others may be listed: they add exactly 0). Linear and Quadratic
// cost one field evaluation (value and derivatives at the centre), Half none; certifying adds an enclosure
// of the Hessian over the cell (rounding non-null), with the value and gradient at the centre for Half too.
LeafEstimate evaluateLeaf(const Field& field, const Box& cell, const uint32_t* ids, size_t count, LeafRule rule,
                          const RoundingBound* rounding, const BoxRefinement& refinement = {});

// The rule's fraction alone.
double leafFraction(const Field& field, const Box& cell, const uint32_t* ids, size_t count, LeafRule rule);

} // namespace mv
