#include "ui/view/section_plane.h"

#include <algorithm>

namespace mv::ui {

bool keptPart(const SectionPlane& section, const Box& extent, Box& box)
{
    if (!section.enabled())
        return true;
    const int a = section.axis;
    const double at = section.coordinate(extent);
    if (section.keepHigh) {
        if (box.hi[a] <= at)
            return false;
        box.lo[a] = std::max(box.lo[a], at);
    } else {
        if (box.lo[a] >= at)
            return false;
        box.hi[a] = std::min(box.hi[a], at);
    }
    return true;
}

} // namespace mv::ui
