#pragma once
#include "field/field.h"

namespace mv {

// What an undetermined cell at the finest level contributes to the estimate.
enum class LeafRule {
    Half,   // the paper's rule (Sect. 3): half the cell's volume
    Linear, // the exact volume of the cell cut by the plane of F's linear model at the cell's centre
    // Linear, plus the first-order change of that volume under the quadratic term of F's Taylor model:
    // the integral of (1/2) x^T H x / |grad F| over the plane's section of the cell
    Quadratic,
};

const char* toString(LeafRule rule);

// The order p of the rule's error c h^p once cells resolve the surface (half 1, linear 2, quadratic 3): the
// error shrinks by 2^p per level, which error control and the solver's extrapolation rely on.
int convergenceOrder(LeafRule rule);

// Fraction of the unit cube [0,1]^3 where n . u < alpha. Exact, and stable when some n_i are 0 or tiny.
double cubeHalfspaceFraction(Vec3 n, double alpha);

// Integral of (1/2) x^T H x over the polygon where the plane a + g . x = 0 cuts the box |x_i| <= half_i
// (x from the box's centre); 0 when the plane misses the box. Exact: the polygon's fan triangles are
// integrated by their edge midpoints, a rule exact for quadratics.
double planeSectionQuadraticIntegral(double a, const Vec3& g, const Eigen::Matrix3d& hessian, const Vec3& half);

// Fraction of the cell (0..1) that the rule counts as liquid; ids are the balls that meet the cell.
// Linear and Quadratic cost one field evaluation (value and derivatives at the centre), Half none.
double leafFraction(const Field& field, const Box& cell, const uint32_t* ids, size_t count, LeafRule rule);

} // namespace mv
