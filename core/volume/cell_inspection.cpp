#include "volume/cell_inspection.h"

#include <algorithm>
#include <limits>

namespace mv {

Range sampleFieldRange(const Field& field, const Box& box, int perAxis)
{
    perAxis = std::max(perAxis, 2);
    Range r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    const Vec3 step = box.size() / double(perAxis - 1);
    for (int i = 0; i < perAxis; ++i)
        for (int j = 0; j < perAxis; ++j)
            for (int k = 0; k < perAxis; ++k) {
                const Vec3 p = box.lo + Vec3(i * step.x(), j * step.y(), k * step.z());
                const double v = field.value(p);
                r.lo = std::min(r.lo, v);
                r.hi = std::max(r.hi, v);
            }
    return r;
}

CellInspection inspectCell(const Field& field, const Box& box, Criterion criterion, int perAxis)
{
    CellInspection c;
    const BallArrays& a = field.arrays();
    // The same test as the subdivision's culling, so the list matches the cell's recorded count.
    for (size_t i = 0; i < a.size(); ++i)
        if (squaredDistance(box, Vec3(a.x[i], a.y[i], a.z[i])) < a.reachSq[i])
            c.balls.push_back(uint32_t(i));
    c.enclosure = inclusion(field, box, c.balls.data(), c.balls.size(), criterion);
    c.state = classify(c.enclosure);
    c.sampled = sampleFieldRange(field, box, perAxis);
    return c;
}

} // namespace mv
