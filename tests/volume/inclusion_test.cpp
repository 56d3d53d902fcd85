// Sect. 3.1 and 3.2: inclusion functions enclose F; the tight one is the tighter; Fig. 2's is the weakest.
#include "volume/inclusion.h"

#include <gtest/gtest.h>

#include <random>

namespace mv {
namespace {

std::vector<uint32_t> meeting(const Field& field, const Box& box)
{
    std::vector<uint32_t> ids;
    for (uint32_t i = 0; i < field.balls().size(); ++i)
        if (squaredDistance(box, field.balls()[i].center) < field.arrays().radiusSq[i])
            ids.push_back(i);
    return ids;
}

// Random boxes over random scenes: dense samples inside each never leave [lb, ub].
TEST(InclusionSect3_2, DenseSamplesNeverLeaveTheEnclosure)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> pos(-2, 2), rad(0.4, 1.5), den(0.2, 2), size(0.01, 1.5);
    for (const char* name : {"murakami", "wyvill", "nishimura", "blender"}) {
        for (int scene = 0; scene < 10; ++scene) {
            std::vector<Ball> balls;
            for (int i = 0; i < 12; ++i)
                balls.push_back(Ball{Vec3(pos(rng), pos(rng), pos(rng)), rad(rng), den(rng)});
            const Field field(balls, kernelByName(name), 0.3);
            for (int b = 0; b < 30; ++b) {
                const Vec3 lo(pos(rng), pos(rng), pos(rng));
                const Box box{lo, lo + Vec3(size(rng), size(rng), size(rng))};
                const auto ids = meeting(field, box);
                const Range tight = inclusion(field, box, ids.data(), ids.size(), Criterion::Tight);
                const Range natural = inclusion(field, box, ids.data(), ids.size(), Criterion::Interval);
                const Range weak = inclusion(field, box, ids.data(), ids.size(), Criterion::Range);
                // The natural extension is valid but never tighter than the exact per-ball ranges.
                EXPECT_LE(natural.lo, tight.lo + 1e-12);
                EXPECT_GE(natural.hi, tight.hi - 1e-12);
                EXPECT_LE(weak.lo, tight.lo + 1e-12);
                EXPECT_GE(weak.hi, tight.hi - 1e-12);
                constexpr int n = 9;
                for (int i = 0; i < n; ++i)
                    for (int j = 0; j < n; ++j)
                        for (int k = 0; k < n; ++k) {
                            const Vec3 t(i / double(n - 1), j / double(n - 1), k / double(n - 1));
                            const Vec3 p = box.lo + (box.size().array() * t.array()).matrix();
                            const double f = field.value(p);
                            EXPECT_GE(f, tight.lo - 1e-12);
                            EXPECT_LE(f, tight.hi + 1e-12);
                            EXPECT_GE(f, natural.lo - 1e-12);
                            EXPECT_LE(f, natural.hi + 1e-12);
                        }
            }
        }
    }
}

// Sect. 3.2: for one ball the enclosure is the exact range, attained at the nearest and farthest points.
TEST(InclusionSect3_2, OneBallRangeIsExact)
{
    const Field field({Ball{Vec3(0.2, 0.1, -0.3), 1.0, 1.0}}, kernelByName("murakami"), 0.25);
    const Box box{Vec3(0.3, -0.2, -0.5), Vec3(0.8, 0.4, 0.1)};
    const uint32_t id = 0;
    const Range r = inclusion(field, box, &id, 1, Criterion::Tight);
    const Vec3 nearest(0.3, 0.1, -0.3), farthest(0.8, -0.2, 0.1);
    EXPECT_NEAR(r.hi, field.value(nearest), 1e-15);
    EXPECT_NEAR(r.lo, field.value(farthest), 1e-15);
}

// Sect. 3.1's x(10 - x) example is the reason: natural interval arithmetic loosens a product.
TEST(InclusionSect3_1, NaturalExtensionIsLooserThanTight)
{
    const Field field({Ball{Vec3(0, 0, 0), 1.0, 1.0}}, kernelByName("murakami"), 0.25);
    const Box box{Vec3(0.2, 0.2, 0.2), Vec3(0.5, 0.5, 0.5)};
    const uint32_t id = 0;
    const Range tight = inclusion(field, box, &id, 1, Criterion::Tight);
    const Range natural = inclusion(field, box, &id, 1, Criterion::Interval);
    EXPECT_GT(natural.hi - natural.lo, 1.5 * (tight.hi - tight.lo));
}

} // namespace
} // namespace mv
