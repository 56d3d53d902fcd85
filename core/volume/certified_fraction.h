#pragma once
#include "field/field.h"
#include "volume/rounding_bound.h"

namespace mv {

// How far certifiedFraction splits a cell where its interval is wide: a box is split in eight while the part
// of the cell its two plane cuts leave undecided (its fraction interval's width times its share of the
// cell's volume) is more than `width`, down to 2^-levels of the cell's edge. Level 0 is the one plane pair
// of the whole cell; each level costs up to eight more Hessian enclosures where it splits.
struct BoxRefinement {
    int levels = 0;
    double width = 1;
};

// A certified enclosure [lo, hi] of the fraction of the cell where F > 0 (issue 14, docs/method.md
// "Certified bounds"). F is modelled about the cell's centre c by Taylor's theorem in integral form: for
// every x with c + x in the cell,
//     F(c + x) = F(c) + g . x + (1/2) x^T M x + (1/2) x^T (H(xi) - M) x,
// with M the Hessian at c and H(xi) inside an entrywise enclosure [H] of the Hessian over the cell; this
// holds for the kernels' C^1 fields (their gradients are Lipschitz, and [H] covers both sides of every join).
// On a box of the cell the model gives two planes that hold {F > 0} between them once widened by the
// rounding bounds, and the exact volumes of the two plane cuts bound the box's fraction. Where the interval
// is wide, the box is split in eight (BoxRefinement) and each sub-box gets a model of its own: the quadratic
// term shrinks with the box's size squared, so the width falls four times per level where the surface is
// smooth, and a ball's jump in f'' only widens the sub-boxes it crosses. Where the gradient is small the
// interval widens to [0, 1].
// boxes, when given, is incremented by the number of boxes modelled (1 when the cell is not split).
Range certifiedFraction(const Field& field, const Box& cell, const uint32_t* ids, size_t count,
                        const RoundingBound& rounding, const BoxRefinement& refinement, uint32_t* boxes = nullptr);

} // namespace mv
