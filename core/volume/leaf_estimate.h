#pragma once
#include "field/field.h"

namespace mv {

// What an undetermined cell at the finest level contributes to the estimate.
enum class LeafRule {
    Half,   // the paper's rule (Sect. 3): half the cell's volume
    Linear, // the exact volume of the cell cut by the plane of F's linear model at the cell's centre
};

const char* toString(LeafRule rule);

// Fraction of the unit cube [0,1]^3 where n . u < alpha. Exact, and stable when some n_i are 0 or tiny.
double cubeHalfspaceFraction(Vec3 n, double alpha);

// Fraction of the cell (0..1) that the rule counts as liquid; ids are the balls that meet the cell.
// Linear costs one field evaluation (value and gradient), Half none.
double leafFraction(const Field& field, const Box& cell, const uint32_t* ids, size_t count, LeafRule rule);

} // namespace mv
