#pragma once
#include "field/box.h"

namespace mv::ui {

// A plane through the octree, normal to one axis, to see into it: the cells between the camera and the
// plane are hidden, the cells it cuts are drawn cut at it (their faces on the plane show what lies inside),
// and the liquid's surface is clipped with them.
struct SectionPlane {
    int axis = -1;         // -1: no section; 0, 1, 2: normal to x, y, z
    double position = 0.5; // where it crosses the liquid's extent (the balls' influence spheres) along the
                           // axis: 0 (lo) .. 1 (hi); the octree's cube is wider, padded to its lattice
    bool keepHigh = true;  // the half kept: above the plane (towards hi) or below it; the view sets it so
                           // that the hidden half is the camera's

    bool enabled() const { return axis >= 0 && axis <= 2; }
    // The plane's coordinate along the axis, in scene units.
    double coordinate(const Box& extent) const
    {
        return extent.lo[axis] + position * (extent.hi[axis] - extent.lo[axis]);
    }
};

// The part of box on the kept side of the plane; false when none of it is (the box is hidden).
bool keptPart(const SectionPlane& section, const Box& extent, Box& box);

} // namespace mv::ui
