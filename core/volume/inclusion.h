#pragma once
#include "field/field.h"

#include <cstdint>

namespace mv {

// How a cell is judged inside or outside the liquid {F > 0} (paper Sect. 3).
enum class Criterion {
    Tight,    // Sect. 3.2: exact per-ball range from min and max of r^2 over the box, summed
    Range,    // Fig. 2: only "the box meets no influence sphere", so only outside is ever certain
    Interval, // Sect. 3.1: natural interval arithmetic on each ball's formula
};

enum class CellState { Outside, Inside, Undetermined };

const char* toString(Criterion c);
const char* toString(CellState s);

// Min and max of |p - c|^2 over the box, per axis as the printed code of Sect. 3.2 does.
struct SquaredDistanceRange {
    double min = 0;
    double max = 0;
};
SquaredDistanceRange squaredDistanceRange(const Box& box, double cx, double cy, double cz);

// An enclosure [lb, ub] of F over the box, from the given balls (those whose influence sphere meets the
// box; the others contribute exactly 0). Range gives the weakest: [-T0, +inf) unless no ball is given.
Range inclusion(const Field& field, const Box& box, const uint32_t* ids, size_t count, Criterion criterion);

// Inside when lb > 0, outside when ub <= 0, undetermined otherwise.
CellState classify(const Range& enclosure);

} // namespace mv
