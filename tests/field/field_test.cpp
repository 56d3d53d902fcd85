// Sect. 2, Eq. (1): F(p) = sum q f(|p - c| / R) - T0, through the spatial index and by brute force.
#include "field/field.h"

#include <gtest/gtest.h>

#include <random>

namespace mv {
namespace {

std::vector<Ball> randomBalls(std::mt19937& rng, int n, double spread)
{
    std::uniform_real_distribution<double> p(-spread, spread), r(0.3, 1.7), q(0.2, 2.0);
    std::vector<Ball> balls;
    for (int i = 0; i < n; ++i)
        balls.push_back(Ball{Vec3(p(rng), p(rng), p(rng)), r(rng), q(rng)});
    return balls;
}

double bruteForce(const std::vector<Ball>& balls, const Kernel& k, double t0, const Vec3& x)
{
    double sum = 0;
    for (const Ball& b : balls)
        sum += b.density * k.value((x - b.center).norm() / b.radius);
    return sum - t0;
}

TEST(FieldEq1, SpatialIndexGivesTheBruteForceValue)
{
    std::mt19937 rng(3);
    for (const char* name : {"murakami", "wyvill", "nishimura", "blender"}) {
        const Kernel& k = kernelByName(name);
        const auto balls = randomBalls(rng, 300, 6.0);
        const Field field(balls, k, 0.3);
        std::uniform_real_distribution<double> p(-8, 8);
        for (int i = 0; i < 2000; ++i) {
            const Vec3 x(p(rng), p(rng), p(rng));
            EXPECT_NEAR(field.value(x), bruteForce(balls, k, 0.3, x), 1e-12) << name;
        }
    }
}

TEST(FieldEq1, GradientMatchesCentralDifferences)
{
    std::mt19937 rng(5);
    for (const char* name : {"murakami", "wyvill", "nishimura", "blender"}) {
        const Field field(randomBalls(rng, 40, 2.0), kernelByName(name), 0.3);
        std::uniform_real_distribution<double> p(-2.5, 2.5);
        for (int i = 0; i < 300; ++i) {
            const Vec3 x(p(rng), p(rng), p(rng));
            const FieldSample s = field.sample(x);
            EXPECT_NEAR(s.value, field.value(x), 1e-13);
            const double h = 1e-6;
            for (int a = 0; a < 3; ++a) {
                Vec3 e = Vec3::Zero();
                e[a] = h;
                EXPECT_NEAR(s.gradient[a], (field.value(x + e) - field.value(x - e)) / (2 * h), 2e-5) << name;
            }
        }
    }
}

// The quadratic leaf rule's model: the Hessian is the derivative of the gradient, for every kernel (and the
// value and gradient agree with the first-order sample).
TEST(FieldEq1, HessianMatchesCentralDifferencesOfTheGradient)
{
    std::mt19937 rng(9);
    for (const char* name : {"murakami", "wyvill", "nishimura", "blender"}) {
        const Field field(randomBalls(rng, 40, 2.0), kernelByName(name), 0.3);
        std::vector<uint32_t> all(field.balls().size());
        for (uint32_t i = 0; i < all.size(); ++i)
            all[i] = i;
        std::uniform_real_distribution<double> p(-2.5, 2.5);
        for (int i = 0; i < 300; ++i) {
            const Vec3 x(p(rng), p(rng), p(rng));
            const SecondOrderSample s = field.secondOrderOver(x, all.data(), all.size());
            const FieldSample first = field.sample(x);
            EXPECT_NEAR(s.value, first.value, 1e-13);
            EXPECT_NEAR((s.gradient - first.gradient).norm(), 0, 1e-12);
            EXPECT_NEAR((s.hessian - s.hessian.transpose()).norm(), 0, 1e-12);
            const double h = 1e-6;
            for (int a = 0; a < 3; ++a) {
                Vec3 e = Vec3::Zero();
                e[a] = h;
                const Vec3 column = (field.sample(x + e).gradient - field.sample(x - e).gradient) / (2 * h);
                for (int b = 0; b < 3; ++b)
                    EXPECT_NEAR(s.hessian(b, a), column[b], 1e-4) << name << " at " << x.transpose();
            }
        }
    }
}

TEST(SpatialIndex, BoxQueryFindsEveryOverlappingSphereOnce)
{
    std::mt19937 rng(9);
    const auto balls = randomBalls(rng, 500, 10.0);
    const SpatialIndex index(balls);
    std::uniform_real_distribution<double> p(-11, 11), w(0.1, 3);
    for (int t = 0; t < 200; ++t) {
        const Vec3 lo(p(rng), p(rng), p(rng));
        const Box box{lo, lo + Vec3(w(rng), w(rng), w(rng))};
        std::vector<int> found(balls.size(), 0);
        index.forEachInBox(box, [&](uint32_t j) { ++found[j]; });
        for (size_t j = 0; j < balls.size(); ++j) {
            const Box sphereBox{balls[j].center - Vec3::Constant(balls[j].radius),
                                balls[j].center + Vec3::Constant(balls[j].radius)};
            const bool meets =
                (sphereBox.lo.array() <= box.hi.array()).all() && (box.lo.array() <= sphereBox.hi.array()).all();
            if (meets)
                EXPECT_EQ(found[j], 1) << j;
            else
                EXPECT_LE(found[j], 1) << j;
        }
    }
}

} // namespace
} // namespace mv
