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

// A certified enclosure [lo, hi] of the fraction of the cell where F > 0 (docs/method.md
// "Certified bounds"). F is modelled about a box's centre c by Taylor's theorem in integral form: for every x
// with c + x in the box,
//     F(c + x) = F(c) + g . x + integral_0^1 (1 - t) x^T H(c + t x) x dt,
// and the last term lies in (1/2) x^T [H] x for an entrywise enclosure [H] of the Hessian over the box; this
// holds for the kernels' C^1 fields (their gradients are Lipschitz, and [H] covers both sides of every join).
// The model gives two planes that hold {F > 0} between them once widened by the rounding bounds, and the
// exact volumes of the two plane cuts bound the box's fraction. Where the interval is wide, the box is split
// in eight (BoxRefinement) and each sub-box gets a model about its own centre: the quadratic term shrinks with
// the box's size squared, so the width falls four times per level where the surface is smooth. A sub-box
// keeps its box's [H] (it holds there too) unless some ball's f'' jumps on the box; only then does it enclose
// the terms over itself. A sub-box on one side of both of its box's planes is decided without a model. Where
// the gradient is small the interval widens to [0, 1].
// boxes, when given, is incremented by the number of boxes modelled (1 when the cell is not split).
Range certifiedFraction(const Field& field, const Box& cell, const uint32_t* ids, size_t count,
                        const RoundingBound& rounding, const BoxRefinement& refinement, uint32_t* boxes = nullptr);

} // namespace mv
