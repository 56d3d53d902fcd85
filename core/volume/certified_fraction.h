#pragma once
#include "field/field.h"
#include "volume/rounding_bound.h"

namespace mv {

// A certified enclosure [lo, hi] of the fraction of the cell where F > 0 (issue 14). With F's value and
// gradient at the centre c and an entrywise enclosure [H] of F's Hessian over the cell, Taylor's theorem in
// integral form gives, for every x with c + x in the cell,
//     F(c) + g . x + r_lo <= F(c + x) <= F(c) + g . x + r_hi,    r in (1/2) x^T [H] x,
// which holds for the kernels' C^1 fields (their gradients are Lipschitz; the Hessian exists almost
// everywhere and [H] covers both sides of an influence sphere). So {F_lin + r_lo > 0} and
// {F_lin + r_hi > 0}, two exact plane cuts of the cell, hold {F > 0} between them, once widened by the
// rounding bounds. Where the gradient is small the planes leave the cell and the interval widens to [0, 1].
// value and gradient are F and grad F at the cell's centre over the same balls.
Range certifiedFraction(const Field& field, const Box& cell, const uint32_t* ids, size_t count, double value,
                        const Vec3& gradient, const RoundingBound& rounding);

} // namespace mv
