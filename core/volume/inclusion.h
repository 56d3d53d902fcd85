#pragma once
#include "enum_names.h"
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

template <>
struct EnumNames<Criterion> {
    static constexpr std::array names = {std::pair{Criterion::Tight, "tight"}, std::pair{Criterion::Range, "range"},
                                         std::pair{Criterion::Interval, "interval"}};
};

template <>
struct EnumNames<CellState> {
    static constexpr std::array names = {std::pair{CellState::Undetermined, "undetermined"},
                                         std::pair{CellState::Inside, "inside"},
                                         std::pair{CellState::Outside, "outside"}};
};

// An enclosure [lb, ub] of F over the box, from the given balls (those whose influence sphere meets the
// box; the others contribute exactly 0). Range gives the weakest: [-T0, +inf) unless no ball is given.
Range inclusion(const Field& field, const Box& box, const uint32_t* ids, size_t count, Criterion criterion);

// Inside when lb > slack, outside when ub <= -slack, undetermined otherwise. The slack is what rounding may
// have cost the enclosure (RoundingBound::value), so that inside and outside are certain, not computed.
CellState classify(const Range& enclosure, double slack = 0);

} // namespace mv
