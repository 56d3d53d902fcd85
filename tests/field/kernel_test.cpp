// Sect. 2, Fig. 1: the common properties of the three kernels, and the exact radius of docs/method.md.
#include "field/kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace mv {
namespace {

class KernelFig1 : public ::testing::TestWithParam<std::string> {};

TEST_P(KernelFig1, SatisfiesTheCommonProperties)
{
    const Kernel& k = kernelByName(GetParam());
    EXPECT_EQ(k.value(0), 1.0);
    EXPECT_NEAR(k.value(1), 0.0, 1e-15);
    EXPECT_EQ(k.value(1.5), 0.0);
    EXPECT_NEAR(k.derivative(0), 0.0, 1e-15);
    EXPECT_NEAR(k.derivative(1 - 1e-12), 0.0, 1e-9);
    double previous = 1.0;
    for (int i = 1; i <= 1000; ++i) {
        const double s = i / 1000.0;
        const double v = k.value(s);
        EXPECT_LE(v, previous) << "monotone at s = " << s;
        previous = v;
        // The derivative matches central differences (C1: no kink, e.g. at Nishimura's s = 1/3).
        if (i < 1000) {
            const double h = 1e-6;
            EXPECT_NEAR(k.derivative(s), (k.value(s + h) - k.value(s - h)) / (2 * h), 1e-6) << "s = " << s;
        }
    }
}

TEST_P(KernelFig1, RadiusAtLevelInvertsTheKernel)
{
    const Kernel& k = kernelByName(GetParam());
    for (double level : {0.05, 0.25, 0.5, 0.7, 0.9})
        EXPECT_NEAR(k.value(k.radiusAtLevel(level)), level, 1e-12) << level;
}

TEST_P(KernelFig1, NaturalExtensionEnclosesTheRange)
{
    const Kernel& k = kernelByName(GetParam());
    for (double lo = 0; lo < 1; lo += 0.07)
        for (double hi = lo; hi <= 1; hi += 0.05) {
            const Range r = k.naturalRangeOverU(lo, hi);
            for (int i = 0; i <= 50; ++i) {
                const double u = lo + (hi - lo) * i / 50;
                EXPECT_LE(r.lo, k.valueAtU(u) + 1e-15);
                EXPECT_GE(r.hi, k.valueAtU(u) - 1e-15);
            }
        }
}

INSTANTIATE_TEST_SUITE_P(Kernels, KernelFig1, ::testing::Values("murakami", "wyvill", "nishimura", "blender"));

// docs/method.md: the transcription's 3/2 (1 - s^2) would jump at s = 1/3; the corrected kernel is continuous.
TEST(NishimuraNotes, ContinuousAtOneThird)
{
    const Kernel& k = kernelByName("nishimura");
    EXPECT_NEAR(k.value(1.0 / 3.0 - 1e-12), k.value(1.0 / 3.0 + 1e-12), 1e-10);
    EXPECT_NEAR(k.value(1.0 / 3.0), 2.0 / 3.0, 1e-15);
}

TEST(KernelRegistry, UnknownNameIsRefused)
{
    EXPECT_EQ(findKernel("blinn"), nullptr);
    EXPECT_EQ(kernelNames(), "murakami, wyvill, nishimura, blender");
}

// The slope d g / du each kernel gives for the Hessian agrees with a difference of g.
TEST_P(KernelFig1, SlopeOfTheGradientFactorMatchesADifference)
{
    const Kernel& k = kernelByName(GetParam());
    for (double u : {0.02, 0.2, 0.35, 0.5, 0.8, 0.97}) {
        const double h = 1e-6;
        const double difference = (k.gradientFactorAtU(u + h) - k.gradientFactorAtU(u - h)) / (2 * h);
        EXPECT_NEAR(k.gradientFactorSlopeAtU(u), difference, 1e-5 * std::max(1.0, std::fabs(difference))) << u;
    }
    EXPECT_EQ(k.gradientFactorSlopeAtU(1.2), 0.0);
}

// The certified bounds rest on two facts about each kernel, checked here densely: |f_u| <= 4, |g| <= 8 and
// |dg| <= 64 on [0, 1) (RoundingBound's constants), and factorRangesOverU gives the exact range of g and dg
// over any interval (each piece between joins is monotone in both).
TEST_P(KernelFig1, DerivativesStayWithinTheRoundingBoundsConstants)
{
    const Kernel& k = kernelByName(GetParam());
    for (int i = 0; i < 100000; ++i) {
        const double u = i / 100000.0;
        EXPECT_LE(std::fabs(0.5 * k.gradientFactorAtU(u)), 4.0) << u; // f_u = g / 2
        EXPECT_LE(std::fabs(k.gradientFactorAtU(u)), 8.0) << u;
        EXPECT_LE(std::fabs(k.gradientFactorSlopeAtU(u)), 64.0) << u;
    }
}

TEST_P(KernelFig1, FactorRangesAreExactOverEveryInterval)
{
    const Kernel& k = kernelByName(GetParam());
    const double ends[] = {0.0, 0.05, 1.0 / 9.0, 0.2, 0.37, 0.5, 0.77, 0.95, 0.999, 1.0, 1.3};
    for (double lo : ends)
        for (double hi : ends) {
            if (!(hi >= lo) || lo >= 1)
                continue;
            Range g, dg;
            k.factorRangesOverU(lo, hi, g, dg);
            Range seenG{INFINITY, -INFINITY}, seenDg{INFINITY, -INFINITY};
            for (int i = 0; i <= 4000; ++i) {
                const double u = lo + (hi - lo) * i / 4000;
                const double a = k.gradientFactorAtU(u), b = k.gradientFactorSlopeAtU(u);
                seenG = {std::min(seenG.lo, a), std::max(seenG.hi, a)};
                seenDg = {std::min(seenDg.lo, b), std::max(seenDg.hi, b)};
            }
            // Encloses every sample, and no wider than the samples and the one-sided limits at the ends.
            EXPECT_LE(g.lo, seenG.lo + 1e-12) << lo << " " << hi;
            EXPECT_GE(g.hi, seenG.hi - 1e-12) << lo << " " << hi;
            EXPECT_LE(dg.lo, seenDg.lo + 1e-12) << lo << " " << hi;
            EXPECT_GE(dg.hi, seenDg.hi - 1e-12) << lo << " " << hi;
            EXPECT_GE(g.lo, seenG.lo - 1e-3 * (1 + std::fabs(seenG.lo))) << lo << " " << hi;
            EXPECT_LE(g.hi, seenG.hi + 1e-3 * (1 + std::fabs(seenG.hi))) << lo << " " << hi;
        }
}

// The Hessian enclosure over a box holds the Hessian at every point of the box.
TEST_P(KernelFig1, HessianEnclosureHoldsTheHessianOverTheBox)
{
    const Kernel& k = kernelByName(GetParam());
    const double x[3] = {0.1, -0.2, 0.3}, y[3] = {0.45, 0.05, -0.4}, z[3] = {-0.2, 0.3, 0.0};
    const double inv[3] = {1.0, 1 / 0.64, 1 / 1.44}, q[3] = {1.0, 0.7, 1.3}, r2[3] = {1.0, 0.64, 1.44};
    const BallView balls{x, y, z, inv, q, r2};
    const uint32_t ids[3] = {0, 1, 2};
    for (double edge : {0.05, 0.3, 1.2}) {
        const double lo[3] = {0.05, -0.1, 0.0}, hi[3] = {0.05 + edge, -0.1 + edge, edge};
        const double centre[3] = {lo[0] + edge / 2, lo[1] + edge / 2, lo[2] + edge / 2};
        TermSums sums;
        k.termSums(centre, lo, hi, balls, ids, 3, sums);
        const Range* h = sums.hessianRange;
        const double* magnitude = sums.magnitude;
        for (int i = 0; i <= 12; ++i)
            for (int j = 0; j <= 12; ++j)
                for (int l = 0; l <= 12; ++l) {
                    const double p[3] = {lo[0] + edge * i / 12, lo[1] + edge * j / 12, lo[2] + edge * l / 12};
                    double gradient[3], hessian[6];
                    k.sampleSecondOrderSum(p, balls, ids, 3, gradient, hessian);
                    for (int e = 0; e < 6; ++e) {
                        EXPECT_LE(h[e].lo, hessian[e] + 1e-12) << edge << " entry " << e;
                        EXPECT_GE(h[e].hi, hessian[e] - 1e-12) << edge << " entry " << e;
                        EXPECT_GE(magnitude[e] + 1e-12, std::fabs(hessian[e]));
                    }
                }
    }
}

// A box counts the balls whose f'' jumps on it (u = 1, or a join of the kernel's formula) and only those: the
// certified bounds re-enclose their terms on sub-boxes and reuse the others' enclosure.
TEST_P(KernelFig1, TermSumsCountTheBallsKinkedOnTheBox)
{
    const Kernel& k = kernelByName(GetParam());
    const double x[2] = {0, 3}, y[2] = {0, 0}, z[2] = {0, 0}, one[2] = {1, 1};
    const BallView balls{x, y, z, one, one, one};
    const uint32_t ids[2] = {0, 1};
    const auto kinks = [&](double from, double to) {
        const double lo[3] = {from, -0.01, -0.01}, hi[3] = {to, 0.01, 0.01};
        const double p[3] = {0.5 * (from + to), 0, 0};
        TermSums sums;
        k.termSums(p, lo, hi, balls, ids, 2, sums);
        return sums.kinks;
    };
    EXPECT_EQ(kinks(0.95, 1.05), 1u); // across ball 0's influence sphere
    EXPECT_EQ(kinks(1.95, 2.05), 1u); // across ball 1's
    EXPECT_EQ(kinks(1.2, 1.3), 0u);   // outside both
    EXPECT_EQ(kinks(0.5, 0.6), 0u);   // inside ball 0, clear of every join (u in [0.25, 0.36])
    const bool joinAtOneThird = std::string(k.name()) == "nishimura"; // u = 1/9
    EXPECT_EQ(kinks(0.3, 0.36), joinAtOneThird ? 1u : 0u);
}

} // namespace
} // namespace mv
