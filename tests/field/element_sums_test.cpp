// Blender's element types and negative elements in the field's loops (field/element_sums.h): the value
// against Blender's densfunc written out here on Eigen's quaternions, the gradient and Hessian against finite
// differences, and the signed tight inclusion (Sect. 3.2) and the certified bounds' Hessian enclosure
// against dense samples over random boxes, boxes across the clamps' ends included.
#include "field/field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mv {
namespace {

Ball element(Shape shape, const Vec3& centre, double radius, double density, const Vec3& size,
             const Eigen::Quaterniond& rotation)
{
    Ball b{centre, radius, density};
    b.shape = shape;
    b.size = size;
    b.rotation = rotation.normalized();
    return b;
}

// Every type, turned, two of them negative, overlapping around the origin.
std::vector<Ball> mixedElements()
{
    const Eigen::Quaterniond turn(0.9, 0.1, 0.2, 0.3), other(0.5, -0.5, 0.3, 0.6);
    Ball capsule{Vec3(-0.6, 0.5, 0.2), 0.9, 1.2, Vec3(0.4, -0.2, 0.3)};
    return {element(Shape::Cube, Vec3(0.1, -0.2, 0.3), 1.0, 1.0, Vec3(0.5, 0.3, 0.2), turn),
            element(Shape::Plane, Vec3(0.8, 0.4, -0.1), 0.8, 1.5, Vec3(0.6, 0.25, 0), other),
            element(Shape::Ellipsoid, Vec3(-0.5, -0.3, -0.4), 0.9, 1.1, Vec3(1.6, 0.7, 1.0), other),
            capsule,
            Ball{Vec3(0.3, 0.3, 0.3), 0.6, -0.8},
            element(Shape::Cube, Vec3(-0.2, 0.1, -0.5), 0.5, -0.6, Vec3(0.2, 0.4, 0.1), turn)};
}

const uint32_t kIds[6] = {0, 1, 2, 3, 4, 5};
constexpr size_t kCount = 6;

// D^2 of Blender's densfunc: the point in the element's frame, each clamped axis beyond its size, or the
// ellipsoid's axes divided by their stretch.
double blenderDistanceSq(const Ball& b, const Vec3& p)
{
    if (b.type() == Shape::Capsule) {
        const double t = std::clamp((p - b.center).dot(b.axis) / b.axis.squaredNorm(), -1.0, 1.0);
        return (p - b.center - t * b.axis).squaredNorm();
    }
    Vec3 local = b.rotation.inverse() * (p - b.center);
    const int clamped = b.shape == Shape::Cube ? 3 : (b.shape == Shape::Plane ? 2 : 0);
    for (int k = 0; k < clamped; ++k)
        local[k] = std::fabs(local[k]) <= b.size[k] ? 0.0 : local[k] - std::copysign(b.size[k], local[k]);
    if (b.shape == Shape::Ellipsoid)
        local = local.cwiseQuotient(b.size);
    return local.squaredNorm();
}

double densfuncSum(const Kernel& k, const std::vector<Ball>& balls, const Vec3& p)
{
    double sum = 0;
    for (const Ball& b : balls)
        sum += b.density * k.value(std::sqrt(blenderDistanceSq(b, p)) / b.radius);
    return sum;
}

class ElementField : public ::testing::TestWithParam<std::string> {};

TEST_P(ElementField, ValueIsBlendersDensfuncForEveryType)
{
    const Kernel& k = kernelByName(GetParam());
    const Field field(mixedElements(), k, 0.25);
    ASSERT_TRUE(field.arrays().elements);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.8, 1.8);
    for (int n = 0; n < 400; ++n) {
        const Vec3 p(u(rng), u(rng), u(rng));
        EXPECT_NEAR(field.value(p) + 0.25, densfuncSum(k, field.balls(), p), 1e-12) << p.transpose();
    }
}

// On point balls and capsules the element loops give what the point and capsule loops give.
TEST_P(ElementField, AgreesWithTheCapsuleLoopsOnBallsAndCapsules)
{
    const Kernel& k = kernelByName(GetParam());
    std::vector<Ball> round = {Ball{Vec3(0.1, -0.2, 0.3), 1.0, 1.0, Vec3(0.5, 0.3, -0.2)},
                               Ball{Vec3(0.9, 0.4, 0.0), 0.8, 0.7}};
    const Field capsules(round, k, 0.25);
    round.push_back(Ball{Vec3(9, 9, 9), 0.5, -1.0}); // far away: forces the element loops, adds nothing here
    const Field elements(round, k, 0.25);
    ASSERT_FALSE(capsules.arrays().elements);
    ASSERT_TRUE(elements.arrays().elements);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (int n = 0; n < 300; ++n) {
        const Vec3 p(u(rng), u(rng), u(rng));
        const SecondOrderSample a = capsules.secondOrderOver(p, kIds, 2), b = elements.secondOrderOver(p, kIds, 2);
        EXPECT_NEAR(a.value, b.value, 1e-13);
        EXPECT_LT((a.gradient - b.gradient).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT((a.hessian - b.hessian).cwiseAbs().maxCoeff(), 1e-11);
    }
}

TEST_P(ElementField, GradientAndHessianMatchFiniteDifferences)
{
    const Kernel& k = kernelByName(GetParam());
    const Field field(mixedElements(), k, 0.25);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    const double h = 1e-5;
    for (int n = 0; n < 300; ++n) {
        const Vec3 p(u(rng), u(rng), u(rng));
        const SecondOrderSample s = field.secondOrderOver(p, kIds, kCount);
        EXPECT_EQ(s.value, field.valueOver(p, kIds, kCount));
        EXPECT_EQ(s.gradient, field.sampleOver(p, kIds, kCount).gradient);
        for (int a = 0; a < 3; ++a) {
            const Vec3 step = h * Vec3::Unit(a);
            // D^2's second derivative jumps at a clamp's end (and f'' at u = 1 and the joins), which puts an
            // error of h times the jump into a central difference across it: a point whose one-sided
            // differences disagree straddles one and is left out.
            const Vec3 plus = field.sampleOver(p + step, kIds, kCount).gradient;
            const Vec3 minus = field.sampleOver(p - step, kIds, kCount).gradient;
            const Vec3 central = (plus - minus) / (2 * h), right = (plus - s.gradient) / h,
                       left = (s.gradient - minus) / h;
            if ((right - left).cwiseAbs().maxCoeff() > 1e-3)
                continue;
            const double fd =
                (field.valueOver(p + step, kIds, kCount) - field.valueOver(p - step, kIds, kCount)) / (2 * h);
            EXPECT_NEAR(s.gradient[a], fd, 1e-6) << p.transpose();
            for (int b = 0; b < 3; ++b)
                EXPECT_NEAR(s.hessian(b, a), central[b], 1e-4) << p.transpose() << " entry " << b << a;
        }
    }
}

std::vector<Box> randomBoxes(int count, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.6, 1.6), e(0.02, 0.9);
    std::vector<Box> boxes;
    for (int n = 0; n < count; ++n) {
        const Vec3 lo(u(rng), u(rng), u(rng)), size(e(rng), e(rng), e(rng));
        boxes.push_back(Box{lo, lo + size});
    }
    return boxes;
}

template <typename Fn>
void forGrid(const Box& box, int steps, Fn&& fn)
{
    for (int i = 0; i <= steps; ++i)
        for (int j = 0; j <= steps; ++j)
            for (int l = 0; l <= steps; ++l)
                fn(box.lo + box.size().cwiseProduct(Vec3(i, j, l) / steps));
}

TEST_P(ElementField, SignedTightInclusionHoldsSampledValues)
{
    const Kernel& k = kernelByName(GetParam());
    const Field field(mixedElements(), k, 0.25);
    const BallView view = field.arrays().view();
    for (const Box& box : randomBoxes(120, 4)) {
        const double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()}, hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
        const Range r = field.kernel().tightSum(lo, hi, view, kIds, kCount);
        forGrid(box, 10, [&](const Vec3& p) {
            const double v = field.valueOver(p, kIds, kCount) + 0.25;
            EXPECT_LE(r.lo, v + 1e-12) << box.lo.transpose();
            EXPECT_GE(r.hi, v - 1e-12) << box.lo.transpose();
        });
        const Vec3 m = box.center();
        const double mid[3] = {m.x(), m.y(), m.z()};
        Range octant[8];
        uint32_t meets[8];
        field.kernel().tightSumOctants(lo, mid, hi, view, kIds, kCount, octant, meets);
        for (int o = 0; o < 8; ++o) {
            const double oLo[3] = {o & 1 ? mid[0] : lo[0], o & 2 ? mid[1] : lo[1], o & 4 ? mid[2] : lo[2]};
            const double oHi[3] = {o & 1 ? hi[0] : mid[0], o & 2 ? hi[1] : mid[1], o & 4 ? hi[2] : mid[2]};
            const Range own = field.kernel().tightSum(oLo, oHi, view, kIds, kCount);
            EXPECT_EQ(octant[o].lo, own.lo);
            EXPECT_EQ(octant[o].hi, own.hi);
            const Box ob{Vec3(oLo[0], oLo[1], oLo[2]), Vec3(oHi[0], oHi[1], oHi[2])};
            // Between the elements that meet the octant and those whose culling sphere does: a capsule's
            // distance here is bounded axis by axis in its frame, looser than the segment's own.
            uint32_t meeting = 0, spheres = 0;
            for (const Ball& b : field.balls()) {
                meeting += meetsInfluence(ob, b);
                spheres += squaredDistance(ob, b.center) < b.reach() * b.reach();
            }
            EXPECT_GE(meets[o], meeting);
            EXPECT_LE(meets[o], spheres);
        }
    }
}

TEST_P(ElementField, CertifiedHessianEnclosureHoldsSampledHessians)
{
    const Kernel& k = kernelByName(GetParam());
    const Field field(mixedElements(), k, 0.25);
    const BallView view = field.arrays().view();
    for (const Box& box : randomBoxes(60, 7)) {
        const double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()}, hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
        const Vec3 c = box.center();
        const double p[3] = {c.x(), c.y(), c.z()};
        TermSums sums;
        k.withElements().termSums(p, lo, hi, view, kIds, kCount, sums);
        const SecondOrderSample atCentre = field.secondOrderOver(c, kIds, kCount);
        EXPECT_NEAR(sums.value - 0.25, atCentre.value, 1e-13);
        forGrid(box, 8, [&](const Vec3& q) {
            const Eigen::Matrix3d h = field.secondOrderOver(q, kIds, kCount).hessian;
            const double entry[6] = {h(0, 0), h(1, 1), h(2, 2), h(0, 1), h(0, 2), h(1, 2)};
            for (int e = 0; e < 6; ++e) {
                EXPECT_LE(sums.hessianRange[e].lo, entry[e] + 1e-10) << q.transpose() << " entry " << e;
                EXPECT_GE(sums.hessianRange[e].hi, entry[e] - 1e-10) << q.transpose() << " entry " << e;
            }
        });
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, ElementField, ::testing::Values("murakami", "wyvill", "nishimura", "blender"));

} // namespace
} // namespace mv
