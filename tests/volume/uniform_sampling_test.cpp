// The uniform-sampling baseline the subdivision of Sect. 3 is compared with (metavol_volume_bench).
#include "test_support.h"

#include "bench/baselines/uniform_sampling.h"
#include "error.h"
#include "field/kernel.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>

namespace mv {
namespace {

// Counting cell centres errs by at most the cells the surface crosses, about area * edge; for a sphere the
// errors of opposite signs mostly cancel, so it does far better than that.
TEST(UniformSampling, Sect3BaselineApproachesTheExactSphere)
{
    const Field field({Ball{Vec3(0.1, -0.2, 0.3), 1.0, 1.0}}, kernelByName("murakami"), 0.25);
    const double exact = test::singleBallVolume(field.kernel(), 1.0, 1.0, 0.25);
    const double r = std::cbrt(exact * 3 / (4 * std::numbers::pi));
    const double area = 4 * std::numbers::pi * r * r;
    for (int resolution : {32, 64, 128}) {
        UniformSamplingOptions o;
        o.resolution = resolution;
        const UniformSamplingResult u = uniformSamplingVolume(field, o);
        EXPECT_DOUBLE_EQ(u.cellEdge, 2.0 / resolution);
        EXPECT_EQ(u.evaluations, uint64_t(resolution) * resolution * resolution);
        EXPECT_DOUBLE_EQ(u.volume, double(u.inside) * std::pow(u.cellEdge, 3));
        EXPECT_LT(std::abs(u.volume - exact), 0.25 * area * u.cellEdge) << "resolution " << resolution;
    }
}

TEST(UniformSampling, CountsEveryCentreWithPositiveFieldWhateverTheThreads)
{
    const Scene scene = test::loadData("fig3-five-balls.json");
    const Field field = test::fieldOf(scene);
    UniformSamplingOptions o;
    o.resolution = 40;
    UniformSamplingResult one, many;
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        one = uniformSamplingVolume(field, o);
    }
    many = uniformSamplingVolume(field, o);
    EXPECT_EQ(one.inside, many.inside);
    uint64_t inside = 0;
    const double h = one.cellEdge;
    for (int k = 0; k < one.cells[2]; ++k)
        for (int j = 0; j < one.cells[1]; ++j)
            for (int i = 0; i < one.cells[0]; ++i)
                inside += field.value(one.grid.lo + h * Vec3(i + 0.5, j + 0.5, k + 0.5)) > 0;
    EXPECT_EQ(one.inside, inside);
    EXPECT_GT(inside, 0u);
}

TEST(UniformSampling, RefusesAGridPastTheBudgetUpFront)
{
    const Field field({Ball{Vec3::Zero(), 1.0, 1.0}}, kernelByName("murakami"), 0.25);
    UniformSamplingOptions o;
    o.resolution = 1000;
    o.sampleBudget = 1'000'000;
    EXPECT_THROW(uniformSamplingVolume(field, o), BudgetRefused);
    o.resolution = 0;
    EXPECT_THROW(uniformSamplingVolume(field, o), InputError);
}

} // namespace
} // namespace mv
