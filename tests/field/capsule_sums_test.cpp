// Capsules in the field's loops (field/capsule_sums.h): the value, gradient and Hessian against the distance
// by sampling and finite differences, and the tight inclusion (Sect. 3.2) and the certified bounds' Hessian
// enclosure against dense samples over random boxes, boxes across a capsule's end planes included.
#include "field/field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mv {
namespace {

// Two capsules (one tilted, one along x) and a point ball, overlapping.
std::vector<Ball> mixedBalls()
{
    Ball tilted{Vec3(0.1, -0.2, 0.3), 1.0, 1.0, Vec3(0.5, 0.3, -0.2)};
    Ball point{Vec3(0.9, 0.4, 0.0), 0.8, 0.7};
    Ball along{Vec3(-0.4, 0.6, -0.3), 1.2, 1.3, Vec3(0.7, 0, 0)};
    return {tilted, point, along};
}

const uint32_t kIds[3] = {0, 1, 2};

// q f(D / R) summed, D by 40001 samples of each segment: an independent reading of the model.
double sampledField(const Kernel& k, const std::vector<Ball>& balls, const Vec3& p)
{
    double sum = 0;
    for (const Ball& b : balls) {
        double best = INFINITY;
        for (int i = 0; i <= 40000; ++i)
            best = std::min(best, (p - (b.center + (-1 + i / 20000.0) * b.axis)).squaredNorm());
        sum += b.density * k.value(std::sqrt(best) / b.radius);
    }
    return sum;
}

class CapsuleField : public ::testing::TestWithParam<std::string> {};

TEST_P(CapsuleField, ValueIsTheKernelOfTheSegmentDistance)
{
    const Kernel& k = kernelByName(GetParam());
    const Field field(mixedBalls(), k, 0.25);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.8, 1.8);
    for (int n = 0; n < 100; ++n) {
        const Vec3 p(u(rng), u(rng), u(rng));
        EXPECT_NEAR(field.value(p) + 0.25, sampledField(k, field.balls(), p), 1e-6) << p.transpose();
        EXPECT_EQ(field.value(p), field.valueOver(p, kIds, 3)) << p.transpose();
    }
}

TEST_P(CapsuleField, GradientAndHessianMatchFiniteDifferences)
{
    const Kernel& k = kernelByName(GetParam());
    const Field field(mixedBalls(), k, 0.25);
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    const double h = 1e-5;
    for (int n = 0; n < 300; ++n) {
        const Vec3 p(u(rng), u(rng), u(rng));
        const SecondOrderSample s = field.secondOrderOver(p, kIds, 3);
        EXPECT_EQ(s.value, field.valueOver(p, kIds, 3));
        EXPECT_EQ(s.gradient, field.sampleOver(p, kIds, 3).gradient);
        for (int a = 0; a < 3; ++a) {
            const Vec3 step = h * Vec3::Unit(a);
            const double fd = (field.valueOver(p + step, kIds, 3) - field.valueOver(p - step, kIds, 3)) / (2 * h);
            EXPECT_NEAR(s.gradient[a], fd, 1e-6) << p.transpose();
            // The Hessian's column a by differences of the gradient; D^2's second derivative jumps at the end
            // planes (and f'' at u = 1 and the joins), so a difference across one may differ: a point whose
            // two gradients come from different formulas is left out by comparing against a one-sided one.
            const Vec3 plus = field.sampleOver(p + step, kIds, 3).gradient;
            const Vec3 minus = field.sampleOver(p - step, kIds, 3).gradient;
            const Vec3 centre = s.gradient;
            const Vec3 central = (plus - minus) / (2 * h), right = (plus - centre) / h, left = (centre - minus) / h;
            if ((right - left).cwiseAbs().maxCoeff() > 1e-3)
                continue;
            for (int b = 0; b < 3; ++b)
                EXPECT_NEAR(s.hessian(b, a), central[b], 1e-4) << p.transpose() << " entry " << b << a;
        }
    }
}

// Random boxes around the balls, a third of them across the tilted capsule's end plane at c + a.
std::vector<Box> randomBoxes(int count, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.6, 1.6), e(0.02, 0.9);
    std::vector<Box> boxes;
    for (int n = 0; n < count; ++n) {
        Vec3 lo(u(rng), u(rng), u(rng));
        const Vec3 size(e(rng), e(rng), e(rng));
        if (n % 3 == 0)
            lo = Vec3(0.6, 0.1, 0.1) + 0.3 * Vec3(u(rng), u(rng), u(rng)) - 0.5 * size;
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

TEST_P(CapsuleField, TightInclusionHoldsSampledValues)
{
    const Kernel& k = kernelByName(GetParam());
    const Field field(mixedBalls(), k, 0.25);
    const BallView view = field.arrays().view();
    for (const Box& box : randomBoxes(90, 4)) {
        const double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()}, hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
        const Range r = field.kernel().tightSum(lo, hi, view, kIds, 3);
        forGrid(box, 12, [&](const Vec3& p) {
            const double v = field.valueOver(p, kIds, 3) + 0.25;
            EXPECT_LE(r.lo, v + 1e-12);
            EXPECT_GE(r.hi, v - 1e-12);
        });
        // The octants in one pass: each the tight sum over its own box.
        const Vec3 m = box.center();
        const double mid[3] = {m.x(), m.y(), m.z()};
        Range octant[8];
        uint32_t meets[8];
        field.kernel().tightSumOctants(lo, mid, hi, view, kIds, 3, octant, meets);
        for (int o = 0; o < 8; ++o) {
            const double oLo[3] = {o & 1 ? mid[0] : lo[0], o & 2 ? mid[1] : lo[1], o & 4 ? mid[2] : lo[2]};
            const double oHi[3] = {o & 1 ? hi[0] : mid[0], o & 2 ? hi[1] : mid[1], o & 4 ? hi[2] : mid[2]};
            const Range own = field.kernel().tightSum(oLo, oHi, view, kIds, 3);
            EXPECT_NEAR(octant[o].lo, own.lo, 1e-14);
            EXPECT_NEAR(octant[o].hi, own.hi, 1e-14);
            const Box ob{Vec3(oLo[0], oLo[1], oLo[2]), Vec3(oHi[0], oHi[1], oHi[2])};
            uint32_t meeting = 0;
            for (const Ball& b : field.balls())
                meeting += meetsInfluence(ob, b);
            EXPECT_EQ(meets[o], meeting);
        }
    }
}

TEST_P(CapsuleField, HessianEnclosureHoldsSampledHessians)
{
    const Kernel& k = kernelByName(GetParam());
    const Field field(mixedBalls(), k, 0.25);
    const BallView view = field.arrays().view();
    for (const Box& box : randomBoxes(60, 9)) {
        const double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()}, hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
        const Vec3 c = box.center();
        const double p[3] = {c.x(), c.y(), c.z()};
        TermSums sums;
        field.kernel().termSums(p, lo, hi, view, kIds, 3, sums);
        const SecondOrderSample at = field.secondOrderOver(c, kIds, 3);
        EXPECT_NEAR(sums.value - 0.25, at.value, 1e-14);
        for (int a = 0; a < 3; ++a)
            EXPECT_NEAR(sums.gradient[a], at.gradient[a], 1e-13);
        forGrid(box, 10, [&](const Vec3& x) {
            const Eigen::Matrix3d hm = field.secondOrderOver(x, kIds, 3).hessian;
            const double entry[6] = {hm(0, 0), hm(1, 1), hm(2, 2), hm(0, 1), hm(0, 2), hm(1, 2)};
            for (int e = 0; e < 6; ++e) {
                EXPECT_LE(sums.hessianRange[e].lo, entry[e] + 1e-12) << "entry " << e << " at " << x.transpose();
                EXPECT_GE(sums.hessianRange[e].hi, entry[e] - 1e-12) << "entry " << e << " at " << x.transpose();
                EXPECT_GE(sums.magnitude[e] + 1e-12, std::fabs(entry[e]));
            }
        });
    }
}

TEST_P(CapsuleField, BoxesAcrossAnEndPlaneCountAsKinked)
{
    const Kernel& k = kernelByName(GetParam());
    const Field field({Ball{Vec3::Zero(), 1.0, 1.0, Vec3(0.5, 0, 0)}}, k, 0.25);
    const double p[3] = {0.5, 0.1, 0.1}, lo[3] = {0.45, 0.05, 0.05}, hi[3] = {0.55, 0.15, 0.15};
    TermSums sums;
    field.kernel().termSums(p, lo, hi, field.arrays().view(), kIds, 1, sums);
    EXPECT_EQ(sums.kinks, 1u);
    const double inside[3] = {0.2, 0.05, 0.05}, insideHi[3] = {0.3, 0.15, 0.15};
    field.kernel().termSums(p, inside, insideHi, field.arrays().view(), kIds, 1, sums);
    EXPECT_EQ(sums.kinks, 0u);
}

// A point ball's term is the same to the bit whether or not the scene also holds capsules.
TEST_P(CapsuleField, PointBallsKeepTheirBitsBesideCapsules)
{
    const Kernel& k = kernelByName(GetParam());
    const Ball point{Vec3(0.9, 0.4, 0.0), 0.8, 0.7};
    const Field alone({point}, k, 0.25);
    const Field mixed({point, Ball{Vec3(9, 9, 9), 1.0, 1.0, Vec3(0, 0, 1)}}, k, 0.25);
    ASSERT_FALSE(alone.arrays().capsules);
    ASSERT_TRUE(mixed.arrays().capsules);
    EXPECT_EQ(&alone.kernel(), &k);
    EXPECT_EQ(&mixed.kernel(), &k.withCapsules());
    EXPECT_STREQ(mixed.kernel().name(), k.name());
    EXPECT_EQ(&mixed.kernel().withCapsules(), &mixed.kernel());
    for (const Box& box : randomBoxes(30, 12)) {
        const double lo[3] = {box.lo.x(), box.lo.y(), box.lo.z()}, hi[3] = {box.hi.x(), box.hi.y(), box.hi.z()};
        const Range a = alone.kernel().tightSum(lo, hi, alone.arrays().view(), kIds, 1);
        const Range b = mixed.kernel().tightSum(lo, hi, mixed.arrays().view(), kIds, 1);
        EXPECT_EQ(a.lo, b.lo);
        EXPECT_EQ(a.hi, b.hi);
        const Vec3 m = box.center();
        const double mid[3] = {m.x(), m.y(), m.z()};
        Range oa[8], ob[8];
        uint32_t ma[8], mb[8];
        alone.kernel().tightSumOctants(lo, mid, hi, alone.arrays().view(), kIds, 1, oa, ma);
        mixed.kernel().tightSumOctants(lo, mid, hi, mixed.arrays().view(), kIds, 1, ob, mb);
        for (int o = 0; o < 8; ++o) {
            EXPECT_EQ(oa[o].lo, ob[o].lo);
            EXPECT_EQ(oa[o].hi, ob[o].hi);
            EXPECT_EQ(ma[o], mb[o]);
        }
        // ProfileKernel::termSums and the capsule loops share PointTerms::addTerm: the two must agree to the bit.
        const Vec3 c = box.center();
        const double p[3] = {c.x(), c.y(), c.z()};
        TermSums ta, tb;
        alone.kernel().termSums(p, lo, hi, alone.arrays().view(), kIds, 1, ta);
        mixed.kernel().termSums(p, lo, hi, mixed.arrays().view(), kIds, 1, tb);
        EXPECT_EQ(ta.value, tb.value);
        EXPECT_EQ(ta.kinks, tb.kinks);
        for (int e = 0; e < 6; ++e) {
            EXPECT_EQ(ta.hessian[e], tb.hessian[e]);
            EXPECT_EQ(ta.hessianRange[e].lo, tb.hessianRange[e].lo);
            EXPECT_EQ(ta.hessianRange[e].hi, tb.hessianRange[e].hi);
            EXPECT_EQ(ta.magnitude[e], tb.magnitude[e]);
        }
        for (int a = 0; a < 3; ++a)
            EXPECT_EQ(ta.gradient[a], tb.gradient[a]);
        const SecondOrderSample sa = alone.secondOrderOver(box.center(), kIds, 1);
        const SecondOrderSample sb = mixed.secondOrderOver(box.center(), kIds, 1);
        EXPECT_EQ(sa.value, sb.value);
        EXPECT_EQ(sa.gradient, sb.gradient);
        EXPECT_EQ(sa.hessian, sb.hessian);
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, CapsuleField, ::testing::Values("murakami", "wyvill", "nishimura", "blender"));

} // namespace
} // namespace mv
