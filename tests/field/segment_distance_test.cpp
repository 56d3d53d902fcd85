// Capsules (the paper's "skeletal primitives" of future work): the distances between a capsule's segment and a
// point, a box and another segment, each against dense sampling.
#include "field/segment_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mv {
namespace {

struct Segment {
    double c[3];
    double a[3];
    double invAxisSq() const
    {
        const double s = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
        return s > 0 ? 1 / s : 0.0;
    }
    void at(double t, double p[3]) const
    {
        for (int k = 0; k < 3; ++k)
            p[k] = c[k] + t * a[k];
    }
};

double sq(const double u[3], const double v[3])
{
    double s = 0;
    for (int k = 0; k < 3; ++k)
        s += (u[k] - v[k]) * (u[k] - v[k]);
    return s;
}

// Random segments, with the degenerate ones a fixed share: a point, and axes along a coordinate axis.
Segment randomSegment(std::mt19937& rng, int which)
{
    std::uniform_real_distribution<double> u(-1, 1);
    Segment s{{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}};
    if (which % 5 == 0)
        s.a[0] = s.a[1] = s.a[2] = 0;
    if (which % 5 == 1)
        s.a[1] = s.a[2] = 0;
    return s;
}

TEST(SegmentDistance, PointDistanceMatchesDenseSampling)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int n = 0; n < 200; ++n) {
        const Segment s = randomSegment(rng, n);
        const double p[3] = {u(rng), u(rng), u(rng)};
        const double d[3] = {p[0] - s.c[0], p[1] - s.c[1], p[2] - s.c[2]};
        double sampled = INFINITY;
        for (int i = 0; i <= 20000; ++i) {
            double x[3];
            s.at(-1 + i / 10000.0, x);
            sampled = std::min(sampled, sq(p, x));
        }
        const double exact = pointSegmentSq(d, s.a, s.invAxisSq());
        EXPECT_LE(exact, sampled + 1e-14) << n;
        EXPECT_GE(exact, sampled - 1e-7) << n;
    }
}

TEST(SegmentDistance, SegmentToSegmentMatchesDenseSampling)
{
    std::mt19937 rng(11);
    for (int n = 0; n < 60; ++n) {
        const Segment s = randomSegment(rng, n), t = randomSegment(rng, n / 5);
        Segment parallel = s; // a shifted copy: the parallel case Ericson's routine treats apart
        parallel.c[0] += 0.3;
        parallel.c[2] -= 0.2;
        for (const Segment& other : {t, parallel}) {
            double sampled = INFINITY;
            for (int i = 0; i <= 400; ++i)
                for (int j = 0; j <= 400; ++j) {
                    double x[3], y[3];
                    s.at(-1 + i / 200.0, x);
                    other.at(-1 + j / 200.0, y);
                    sampled = std::min(sampled, sq(x, y));
                }
            const double exact = segmentSegmentSq(s.c, s.a, other.c, other.a);
            EXPECT_LE(exact, sampled + 1e-12) << n;
            EXPECT_GE(exact, sampled - 2e-4) << n;
            EXPECT_NEAR(exact, segmentSegmentSq(other.c, other.a, s.c, s.a), 1e-12) << n;
        }
    }
}

TEST(SegmentDistance, BoxDistancesBoundDenseSamplingTightly)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.5, 1.5), e(0.01, 1.2);
    for (int n = 0; n < 150; ++n) {
        const Segment s = randomSegment(rng, n);
        double lo[3], hi[3];
        for (int k = 0; k < 3; ++k) {
            lo[k] = u(rng);
            hi[k] = lo[k] + e(rng);
        }
        // The least distance: the box's own distance to 20001 points of the segment.
        double sampledMin = INFINITY;
        for (int i = 0; i <= 20000; ++i) {
            double x[3], d2 = 0;
            s.at(-1 + i / 10000.0, x);
            for (int k = 0; k < 3; ++k) {
                const double out = std::max({lo[k] - x[k], 0.0, x[k] - hi[k]});
                d2 += out * out;
            }
            sampledMin = std::min(sampledMin, d2);
        }
        const double minSq = boxSegmentMinSq(lo, hi, s.c, s.a);
        EXPECT_LE(minSq, sampledMin) << n;
        EXPECT_GE(minSq, sampledMin - 1e-6) << n;
        // The greatest: a grid of the box's points, corners included.
        double sampledMax = 0;
        for (int i = 0; i <= 10; ++i)
            for (int j = 0; j <= 10; ++j)
                for (int k = 0; k <= 10; ++k) {
                    const double d[3] = {lo[0] + (hi[0] - lo[0]) * i / 10 - s.c[0],
                                         lo[1] + (hi[1] - lo[1]) * j / 10 - s.c[1],
                                         lo[2] + (hi[2] - lo[2]) * k / 10 - s.c[2]};
                    sampledMax = std::max(sampledMax, pointSegmentSq(d, s.a, s.invAxisSq()));
                }
        const double maxSq = boxSegmentMaxSq(lo, hi, s.c, s.a, s.invAxisSq());
        EXPECT_GE(maxSq, sampledMax) << n;
        EXPECT_LE(maxSq, sampledMax * (1 + 1e-9) + 1e-12) << n; // a corner attains it
    }
}

TEST(SegmentDistance, BoxTouchingTheSegmentIsAtDistanceZero)
{
    const Segment s{{0, 0, 0}, {1, 0.5, 0}};
    const double lo[3] = {0.5, 0.2, -0.1}, hi[3] = {0.6, 0.3, 0.1};
    EXPECT_EQ(boxSegmentMinSq(lo, hi, s.c, s.a), 0.0);
}

TEST(SegmentDistance, ParameterRangeHoldsEverySampledParameter)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.5, 1.5), e(0.01, 1.0);
    for (int n = 0; n < 100; ++n) {
        const Segment s = randomSegment(rng, 2 + n % 3);
        double lo[3], hi[3], tLo, tHi;
        for (int k = 0; k < 3; ++k) {
            lo[k] = u(rng);
            hi[k] = lo[k] + e(rng);
        }
        parameterRange(lo, hi, s.c, s.a, s.invAxisSq(), tLo, tHi);
        for (int i = 0; i <= 6; ++i)
            for (int j = 0; j <= 6; ++j)
                for (int k = 0; k <= 6; ++k) {
                    const double d[3] = {lo[0] + (hi[0] - lo[0]) * i / 6 - s.c[0],
                                         lo[1] + (hi[1] - lo[1]) * j / 6 - s.c[1],
                                         lo[2] + (hi[2] - lo[2]) * k / 6 - s.c[2]};
                    double raw;
                    segmentParameter(d, s.a, s.invAxisSq(), raw);
                    EXPECT_LE(tLo, raw);
                    EXPECT_GE(tHi, raw);
                }
    }
}

} // namespace
} // namespace mv
