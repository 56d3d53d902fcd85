// Sect. 2, Fig. 1: the common properties of the three kernels, and NOTES.md's exact radius.
#include "field/kernel.h"

#include <gtest/gtest.h>

#include <cmath>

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
            const Range r = k.naturalRangeSq(lo, hi);
            for (int i = 0; i <= 50; ++i) {
                const double u = lo + (hi - lo) * i / 50;
                EXPECT_LE(r.lo, k.valueSq(u) + 1e-15);
                EXPECT_GE(r.hi, k.valueSq(u) - 1e-15);
            }
        }
}

INSTANTIATE_TEST_SUITE_P(Kernels, KernelFig1, ::testing::Values("murakami", "wyvill", "nishimura"));

// NOTES.md: the transcription's 3/2 (1 - s^2) would jump at s = 1/3; the corrected kernel is continuous.
TEST(NishimuraNotes, ContinuousAtOneThird)
{
    const Kernel& k = kernelByName("nishimura");
    EXPECT_NEAR(k.value(1.0 / 3.0 - 1e-12), k.value(1.0 / 3.0 + 1e-12), 1e-10);
    EXPECT_NEAR(k.value(1.0 / 3.0), 2.0 / 3.0, 1e-15);
}

TEST(KernelRegistry, UnknownNameIsRefused)
{
    EXPECT_EQ(findKernel("blinn"), nullptr);
    EXPECT_EQ(kernelNames(), "murakami, wyvill, nishimura");
}

// The slope d g / du each kernel gives for the Hessian agrees with a difference of g, and a kernel that
// gives only f and g (as a fourth kernel may) gets that difference.
class SlopeOnly final : public KernelWith<SlopeOnly> {
public:
    static double f(double u) { return u < 1 ? (1 - u) * (1 - u) : 0.0; }
    static double g(double u) { return u < 1 ? -4 * (1 - u) : 0.0; }
    const char* name() const override { return "slope-only"; }
    Range naturalRangeSq(double uLo, double uHi) const override { return {f(uHi), f(uLo)}; }
};

TEST_P(KernelFig1, SlopeOfTheGradientFactorMatchesADifference)
{
    const Kernel& k = kernelByName(GetParam());
    for (double u : {0.02, 0.2, 0.35, 0.5, 0.8, 0.97}) {
        const double h = 1e-6;
        const double difference = (k.gradientFactorSq(u + h) - k.gradientFactorSq(u - h)) / (2 * h);
        EXPECT_NEAR(k.gradientFactorSlopeSq(u), difference, 1e-5 * std::max(1.0, std::fabs(difference))) << u;
    }
    EXPECT_EQ(k.gradientFactorSlopeSq(1.2), 0.0);
    const SlopeOnly fallback;
    EXPECT_NEAR(fallback.gradientFactorSlopeSq(0.4), 4.0, 1e-8);
}

} // namespace
} // namespace mv
