#include "ui/view/palette.h"

#include <algorithm>

namespace mv::ui {

Rgb setColour(size_t set)
{
    // Tableau 10: distinguishable on a projector and for the common colour-vision deficiencies.
    static constexpr std::array<Rgb, 10> kColours{{
        {0.306, 0.475, 0.655},
        {0.949, 0.557, 0.169},
        {0.882, 0.341, 0.349},
        {0.463, 0.718, 0.698},
        {0.349, 0.631, 0.310},
        {0.929, 0.788, 0.282},
        {0.690, 0.478, 0.631},
        {1.000, 0.616, 0.655},
        {0.612, 0.459, 0.373},
        {0.729, 0.690, 0.675},
    }};
    return kColours[set % kColours.size()];
}

Rgb insideShade(int level, int coarsest, int finest)
{
    constexpr double kLightest = 0.6; // of the way to white at the coarsest level: still readable as legend text
    const double t = finest > coarsest ? double(finest - level) / (finest - coarsest) : 0.0;
    Rgb c = kInsideColour;
    for (double& v : c)
        v += kLightest * std::clamp(t, 0.0, 1.0) * (1.0 - v);
    return c;
}

} // namespace mv::ui
