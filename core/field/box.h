#pragma once
#include "field/element_frame.h"
#include "field/segment_distance.h"
#include "scene/scene.h"

#include <algorithm>

namespace mv {

// Axis-aligned box [lo, hi] (scene units).
struct Box {
    Vec3 lo = Vec3::Zero();
    Vec3 hi = Vec3::Zero();

    Vec3 center() const { return 0.5 * (lo + hi); }
    Vec3 size() const { return hi - lo; }
    double volume() const { return std::max(0.0, (hi - lo).prod()); }
    bool empty() const { return !(lo.array() <= hi.array()).all(); }
};

// Smallest squared distance from p to the box; 0 inside.
inline double squaredDistance(const Box& box, const Vec3& p)
{
    double d2 = 0;
    for (int a = 0; a < 3; ++a) {
        const double d = p[a] < box.lo[a] ? box.lo[a] - p[a] : (p[a] > box.hi[a] ? p[a] - box.hi[a] : 0.0);
        d2 += d * d;
    }
    return d2;
}

// The box of a ball's influence region: its skeleton's box (the segment's, for a capsule) grown by R; for a
// plane or cube the turned box of its half sizes grown by R, for an ellipsoid the box of its semi-axes R s_k.
inline Box influenceBox(const Ball& b)
{
    Vec3 reach = b.axis.cwiseAbs() + Vec3::Constant(b.radius);
    if (b.shape != Shape::Ball) {
        const Eigen::Matrix3d turn = b.rotation.toRotationMatrix();
        reach = b.shape == Shape::Ellipsoid ? Vec3(b.radius * (turn * b.size.asDiagonal()).rowwise().norm())
                                            : Vec3(turn.cwiseAbs() * b.size + Vec3::Constant(b.radius));
        reach *= 1 + 0x1p-40; // past the rotation's roundings: the index must list every bin the region meets
    }
    return Box{b.center - reach, b.center + reach};
}

// Whether the box meets the ball's influence region (within R of its skeleton). A capsule's distance is a
// lower bound within 2^-40 (segment_distance.h), so a box that only grazes it may count as meeting; so may a
// box near a plane, ellipsoid or cube, whose distance is bounded as the element loops bound it
// (elementBoxNearSq).
inline bool meetsInfluence(const Box& box, const Ball& b)
{
    if (b.shape != Shape::Ball) {
        const ElementFrame f = elementFrame(b);
        const double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()}, hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
        const double c[3] = {b.center.x(), b.center.y(), b.center.z()};
        return elementBoxNearSq(f.m, f.half, c, lo, hi) < b.radius * b.radius;
    }
    if (!b.isCapsule())
        return squaredDistance(box, b.center) < b.radius * b.radius;
    const double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()}, hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
    const double c[3] = {b.center.x(), b.center.y(), b.center.z()}, a[3] = {b.axis.x(), b.axis.y(), b.axis.z()};
    return boxSegmentMinSq(lo, hi, c, a) < b.radius * b.radius;
}

// Bounding box of the influence regions; an empty box for no balls.
Box influenceBounds(const std::vector<Ball>& balls);

} // namespace mv
