#pragma once
#include <array>
#include <cstddef>

namespace mv::ui {

using Rgb = std::array<double, 3>; // 0..1

// One colour per set (connected component), cycling after ten; the same in the view, the tables and plots.
Rgb setColour(size_t set);

// Octree cell states, as in the legend.
constexpr Rgb kInsideColour{0.16, 0.42, 0.80};
constexpr Rgb kUndeterminedColour{0.95, 0.55, 0.10};
constexpr Rgb kOutsideColour{0.62, 0.62, 0.62};
constexpr Rgb kEdgeColour{0.15, 0.15, 0.15};
constexpr Rgb kCubeColour{0.25, 0.25, 0.30};
constexpr Rgb kSelectionColour{1.0, 0.85, 0.0};
// A negative element's region: it carves the liquid, so it wears no set's colour.
constexpr Rgb kNegativeColour{0.80, 0.10, 0.35};
// An inside cell of this level among inside cells from coarsest to finest: lighter as it is coarser, so that
// the big cells of the interior stand apart from the fine ones at the surface.
Rgb insideShade(int level, int coarsest, int finest);
// The liquid: a cool blue.
constexpr Rgb kSurfaceColour{0.30, 0.58, 0.92};

} // namespace mv::ui
