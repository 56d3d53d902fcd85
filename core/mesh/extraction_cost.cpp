#include "mesh/extraction_cost.h"

#include "error.h"
#include "number_text.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mv {

namespace {

constexpr int kProbePerAxis = 17;
// The largest coordinate a mesh may have and the smallest cell edge relative to it: floats hold 3.4e38 and
// 24 bits, and a cell must stay at least about a thousand float steps wide for its points to stay apart.
constexpr double kLargestCoordinate = 1e37;
constexpr double kSmallestCellEdge = 1e-35;
constexpr double kSmallestRelativeCell = 1e-4;

} // namespace

double predictExtractionTerms(const Field& field, const SampleGrid& grid)
{
    const Box box = grid.box();
    double near = 0;
    int probes = 0;
    for (int k = 0; k < kProbePerAxis; ++k)
        for (int j = 0; j < kProbePerAxis; ++j)
            for (int i = 0; i < kProbePerAxis; ++i) {
                const Vec3 t(i + 0.5, j + 0.5, k + 0.5);
                const Vec3 p = box.lo + (box.hi - box.lo).cwiseProduct(t / double(kProbePerAxis));
                near += double(field.index().candidatesAt(p).size());
                ++probes;
            }
    return double(grid.samples()) * near / probes;
}

void checkFloatRange(const SampleGrid& grid, const std::string& scenePath)
{
    const Box box = grid.box();
    const double largest = std::max(box.lo.cwiseAbs().maxCoeff(), box.hi.cwiseAbs().maxCoeff());
    const double relative = grid.cellEdge / std::max(largest, std::numeric_limits<double>::min());
    std::string why;
    if (largest > kLargestCoordinate)
        why = "the mesh's coordinates reach " + human(largest) + ", past the " + human(kLargestCoordinate) +
              " that the single-precision points of mesh files hold";
    else if (grid.cellEdge < kSmallestCellEdge)
        why = "the grid's cells are " + human(grid.cellEdge) + " across, below the " + human(kSmallestCellEdge) +
              " that the single-precision points of mesh files resolve";
    else if (relative < kSmallestRelativeCell)
        why = "the grid's cells (" + human(grid.cellEdge) + ") are too small beside the coordinates (" +
              human(largest) + ") for single-precision points to keep them apart";
    if (!why.empty())
        throw InputError(scenePath + ": " + why +
                         "; scale the scene (centres and radii by one factor) or move it near the origin, then "
                         "scale the mesh back in the program that reads it. metavol volume measures it as it is");
}

} // namespace mv
