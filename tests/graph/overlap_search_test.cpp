// Condition I over a whole scene (Sect. 4.1): the overlap search finds exactly the pairs a pair-by-pair scan
// finds, for any spread of radii, with capsules, and stops when asked.
#include "graph/overlap_search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <utility>

namespace mv {
namespace {

using Pairs = std::set<std::pair<uint32_t, uint32_t>>;

// The oracle: every pair, with the distance computed here from the definition (points only, or capsules
// sampled densely along both segments: a test scene's capsules are short, so the sampled distance decides).
Pairs everyPair(const std::vector<Ball>& balls)
{
    Pairs out;
    for (uint32_t i = 0; i < balls.size(); ++i)
        for (uint32_t j = i + 1; j < balls.size(); ++j) {
            const double reach = balls[i].radius + balls[j].radius;
            double d2 = (balls[i].center - balls[j].center).squaredNorm();
            const double far = reach + balls[i].axis.norm() + balls[j].axis.norm();
            if ((balls[i].isCapsule() || balls[j].isCapsule()) && d2 < far * far) {
                constexpr int kSamples = 400;
                d2 = INFINITY;
                for (int s = 0; s <= kSamples; ++s)
                    for (int t = 0; t <= kSamples; ++t) {
                        const Vec3 p = balls[i].center + (2.0 * s / kSamples - 1) * balls[i].axis;
                        const Vec3 q = balls[j].center + (2.0 * t / kSamples - 1) * balls[j].axis;
                        d2 = std::min(d2, (p - q).squaredNorm());
                    }
            }
            if (d2 < reach * reach)
                out.insert({i, j});
        }
    return out;
}

Pairs searched(const std::vector<Ball>& balls)
{
    Pairs out;
    size_t calls = 0;
    EXPECT_TRUE(forEachOverlap(balls, [&](uint32_t i, uint32_t j) {
        EXPECT_LT(i, j);
        out.insert({i, j});
        ++calls;
        return true;
    }));
    EXPECT_EQ(calls, out.size()) << "a pair reported twice";
    return out;
}

std::vector<Ball> cloud(size_t n, double side, const std::function<double(std::mt19937&)>& radius, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, side);
    std::vector<Ball> balls(n);
    for (Ball& b : balls) {
        b.center = Vec3(u(rng), u(rng), u(rng));
        b.radius = radius(rng);
        b.density = 1;
    }
    return balls;
}

TEST(OverlapSearchSect4_1, EqualRadiiGiveThePairByPairEdges)
{
    const auto balls = cloud(
        1500, 20, [](std::mt19937&) { return 1.0; }, 1);
    const Pairs expected = everyPair(balls);
    EXPECT_GT(expected.size(), 1000u);
    EXPECT_EQ(searched(balls), expected);
}

TEST(OverlapSearchSect4_1, HeavyTailedRadiiGiveThePairByPairEdges)
{
    // Log-normal radii over three decades, and a few balls as wide as the scene.
    auto balls = cloud(
        1200, 30, [](std::mt19937& rng) { return std::lognormal_distribution<double>(-1, 1.2)(rng); }, 2);
    for (int k = 0; k < 5; ++k)
        balls[size_t(100 * k)].radius = 15 + k;
    EXPECT_EQ(searched(balls), everyPair(balls));
}

TEST(OverlapSearchSect4_1, CoincidentAndTinyBallsGiveThePairByPairEdges)
{
    auto balls = cloud(
        300, 5, [](std::mt19937& rng) { return std::uniform_real_distribution<double>(1e-9, 0.5)(rng); }, 3);
    for (size_t i = 0; i < 60; ++i)
        balls[i].center = Vec3(1, 2, 3); // one point
    EXPECT_EQ(searched(balls), everyPair(balls));
}

TEST(OverlapSearchSect4_1, CapsulesGiveThePairByPairEdges)
{
    auto balls = cloud(
        200, 12, [](std::mt19937& rng) { return std::uniform_real_distribution<double>(0.3, 0.9)(rng); }, 4);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (size_t i = 0; i < balls.size(); i += 3)
        balls[i].axis = Vec3(u(rng), u(rng), u(rng));
    EXPECT_EQ(searched(balls), everyPair(balls));
}

TEST(OverlapSearchSect4_1, StopsWhenAskedAndSaysSo)
{
    const auto balls = cloud(
        500, 5, [](std::mt19937&) { return 1.0; }, 6);
    size_t calls = 0;
    EXPECT_FALSE(forEachOverlap(balls, [&](uint32_t, uint32_t) { return ++calls < 7; }));
    EXPECT_EQ(calls, 7u);
}

} // namespace
} // namespace mv
