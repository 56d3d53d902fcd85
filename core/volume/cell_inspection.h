#pragma once
#include "field/field.h"
#include "volume/inclusion.h"

#include <vector>

namespace mv {

// What the subdivision debugger shows for one cell: the balls the subdivision keeps for it, the
// criterion's enclosure [lb, ub] of F over it, and F's range sampled inside it, which the enclosure
// must contain (Sect. 3.2).
struct CellInspection {
    std::vector<uint32_t> balls; // influence sphere meets the box (|p - c|^2 < R^2 somewhere), ascending
    Range enclosure;             // inclusion(field, box, balls, criterion)
    Range sampled;               // min and max of F over a perAxis^3 lattice spanning the box
    CellState state = CellState::Undetermined;
};

// Smallest and largest F over a perAxis^3 lattice of points spanning the box, corners included.
// perAxis < 2 counts as 2.
Range sampleFieldRange(const Field& field, const Box& box, int perAxis);

CellInspection inspectCell(const Field& field, const Box& box, Criterion criterion, int perAxis = 9);

} // namespace mv
