#pragma once
#include "field/box.h"
#include "field/kernel.h"
#include "field/spatial_index.h"

#include <vector>

namespace mv {

// The balls in the layout the inner loops want: one array per quantity.
struct BallArrays {
    std::vector<double> x, y, z;
    std::vector<double> radiusSq;    // R^2
    std::vector<double> invRadiusSq; // 1 / R^2
    std::vector<double> density;     // q
    // Filled only when some ball is a capsule (capsules true): half-axes and 1 / |a|^2 (0 for a point ball).
    std::vector<double> ax, ay, az, invAxisSq;
    // The culling sphere about each centre, squared: (R + |a|)^2, which holds the capsule's region; R^2 for a
    // point ball, whose culling is then its own influence sphere.
    std::vector<double> reachSq;
    bool capsules = false;
    // Filled only when some element needs the element loops (elements true, needsElementLoops): every
    // element's ElementFrame, M row-major (9 each) and half sizes (3 each).
    std::vector<double> frame, half;
    bool elements = false;

    size_t size() const { return x.size(); }
    BallView view() const
    {
        BallView v{x.data(), y.data(), z.data(), invRadiusSq.data(), density.data(), radiusSq.data()};
        if (capsules) {
            v.ax = ax.data();
            v.ay = ay.data();
            v.az = az.data();
            v.invAxisSq = invAxisSq.data();
        }
        if (elements) {
            v.frame = frame.data();
            v.half = half.data();
        }
        return v;
    }
};

struct FieldSample {
    double value = 0;             // F(p)
    Vec3 gradient = Vec3::Zero(); // grad F(p)
};

// F, its gradient and its Hessian at one point: the second-order Taylor model of F there.
struct SecondOrderSample {
    double value = 0;
    Vec3 gradient = Vec3::Zero();
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
};

// F(p) = sum_i q_i f(D_i(p) / R_i) - T0 (paper Eq. 1), with D_i the distance to the centre, to the segment
// c_i +- a_i for a capsule, or in the element's frame for Blender's other types (Shape); the liquid is {F > 0}.
// Immutable once built, so it may be shared by threads.
class Field {
public:
    Field(std::vector<Ball> balls, const Kernel& kernel, double threshold);

    double value(const Vec3& p) const;
    FieldSample sample(const Vec3& p) const;
    // F at p from the given balls only (the octree's culled list); no index involved.
    double valueOver(const Vec3& p, const uint32_t* ids, size_t count) const;
    FieldSample sampleOver(const Vec3& p, const uint32_t* ids, size_t count) const;
    SecondOrderSample secondOrderOver(const Vec3& p, const uint32_t* ids, size_t count) const;

    const std::vector<Ball>& balls() const { return balls_; }
    const BallArrays& arrays() const { return arrays_; }
    // The scene's kernel; for a field with capsules its withCapsules() variant (same f, same name).
    const Kernel& kernel() const { return *kernel_; }
    double threshold() const { return threshold_; }
    const SpatialIndex& index() const { return index_; }
    Box bounds() const { return influenceBounds(balls_); }

private:
    // The element loops and their arrays, for a field with some element that needs them.
    void useElementLoops(const Kernel& kernel);

    std::vector<Ball> balls_;
    BallArrays arrays_;
    const Kernel* kernel_;
    double threshold_;
    SpatialIndex index_;
};

} // namespace mv
