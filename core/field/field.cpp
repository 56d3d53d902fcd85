#include "field/field.h"

#include "field/element_frame.h"

#include <algorithm>

namespace mv {

Field::Field(std::vector<Ball> balls, const Kernel& kernel, double threshold)
    : balls_(std::move(balls)), kernel_(&kernel), threshold_(threshold), index_(balls_)
{
    const size_t n = balls_.size();
    for (auto* v : {&arrays_.x, &arrays_.y, &arrays_.z, &arrays_.radiusSq, &arrays_.invRadiusSq, &arrays_.density})
        v->resize(n);
    for (size_t i = 0; i < n; ++i) {
        const Ball& b = balls_[i];
        arrays_.x[i] = b.center.x();
        arrays_.y[i] = b.center.y();
        arrays_.z[i] = b.center.z();
        arrays_.radiusSq[i] = b.radius * b.radius;
        arrays_.invRadiusSq[i] = 1.0 / (b.radius * b.radius);
        arrays_.density[i] = b.density;
        arrays_.capsules = arrays_.capsules || b.isCapsule();
    }
    arrays_.reachSq = arrays_.radiusSq;
    if (anyElement(balls_)) {
        useElementLoops(kernel);
        return;
    }
    if (!arrays_.capsules)
        return;
    kernel_ = &kernel.withCapsules(); // the loops over segment distances
    for (auto* v : {&arrays_.ax, &arrays_.ay, &arrays_.az, &arrays_.invAxisSq})
        v->resize(n);
    for (size_t i = 0; i < n; ++i) {
        const Ball& b = balls_[i];
        arrays_.ax[i] = b.axis.x();
        arrays_.ay[i] = b.axis.y();
        arrays_.az[i] = b.axis.z();
        arrays_.invAxisSq[i] = b.isCapsule() ? 1.0 / b.axis.squaredNorm() : 0.0;
        if (!b.isCapsule())
            continue;
        // Widened past the roundings of the culling's distances: a box that meets the region is never dropped.
        const double reach = b.reach() * (1 + 0x1p-40);
        arrays_.reachSq[i] = reach * reach;
    }
}

void Field::useElementLoops(const Kernel& kernel)
{
    kernel_ = &kernel.withElements();
    arrays_.elements = true;
    arrays_.capsules = false; // the element loops take capsules as elements, without the axis arrays
    const size_t n = balls_.size();
    arrays_.frame.resize(9 * n);
    arrays_.half.resize(3 * n);
    for (size_t i = 0; i < n; ++i) {
        const ElementFrame f = elementFrame(balls_[i]);
        std::copy(f.m, f.m + 9, arrays_.frame.begin() + std::ptrdiff_t(9 * i));
        std::copy(f.half, f.half + 3, arrays_.half.begin() + std::ptrdiff_t(3 * i));
        // Widened past the roundings of the culling's distances: a box that meets the region is never dropped.
        const double reach = balls_[i].reach() * (1 + 0x1p-40);
        arrays_.reachSq[i] = reach * reach;
    }
}

double Field::valueOver(const Vec3& p, const uint32_t* ids, size_t count) const
{
    if (arrays_.capsules || arrays_.elements)
        return sampleOver(p, ids, count).value;
    double sum = 0;
    for (size_t k = 0; k < count; ++k) {
        const uint32_t i = ids[k];
        const double dx = p.x() - arrays_.x[i], dy = p.y() - arrays_.y[i], dz = p.z() - arrays_.z[i];
        const double u = (dx * dx + dy * dy + dz * dz) * arrays_.invRadiusSq[i];
        if (u < 1)
            sum += arrays_.density[i] * kernel_->valueAtU(u);
    }
    return sum - threshold_;
}

FieldSample Field::sampleOver(const Vec3& p, const uint32_t* ids, size_t count) const
{
    const double at[3] = {p.x(), p.y(), p.z()};
    double g[3];
    FieldSample s;
    s.value = kernel_->sampleSum(at, arrays_.view(), ids, count, g) - threshold_;
    s.gradient = Vec3(g[0], g[1], g[2]);
    return s;
}

SecondOrderSample Field::secondOrderOver(const Vec3& p, const uint32_t* ids, size_t count) const
{
    const double at[3] = {p.x(), p.y(), p.z()};
    double g[3], h[6];
    SecondOrderSample s;
    s.value = kernel_->sampleSecondOrderSum(at, arrays_.view(), ids, count, g, h) - threshold_;
    s.gradient = Vec3(g[0], g[1], g[2]);
    s.hessian << h[0], h[3], h[4], h[3], h[1], h[5], h[4], h[5], h[2];
    return s;
}

double Field::value(const Vec3& p) const
{
    const auto& ids = index_.candidatesAt(p);
    return valueOver(p, ids.data(), ids.size());
}

FieldSample Field::sample(const Vec3& p) const
{
    const auto& ids = index_.candidatesAt(p);
    return sampleOver(p, ids.data(), ids.size());
}

} // namespace mv
