// The ray's entry into an element's influence region {D < R} (field/region_ray.h), which the window's
// picking takes: for every type, turned, positive and negative, against D written out here from the scene
// format's table and sampled densely along the ray, and against entries worked out by hand.
#include "field/region_ray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace mv {
namespace {

Ball element(Shape shape, const Vec3& centre, double radius, double density, const Vec3& size,
             const Eigen::Quaterniond& rotation = Eigen::Quaterniond::Identity())
{
    Ball b{centre, radius, density};
    b.shape = shape;
    b.size = size;
    b.rotation = rotation.normalized();
    return b;
}

// D as docs/scene-format.md defines it, from the rotation itself rather than the loops' frame.
double distanceD(const Ball& b, const Vec3& p)
{
    if (b.type() == Shape::Capsule) {
        const double t = std::clamp((p - b.center).dot(b.axis) / b.axis.squaredNorm(), -1.0, 1.0);
        return (p - b.center - t * b.axis).norm();
    }
    const Vec3 local = b.rotation.conjugate() * (p - b.center);
    switch (b.type()) {
    case Shape::Ellipsoid: return local.cwiseQuotient(b.size).norm();
    case Shape::Plane:
    case Shape::Cube: {
        const Vec3 h(b.size.x(), b.size.y(), b.type() == Shape::Plane ? 0.0 : b.size.z());
        return (local - local.cwiseMax(-h).cwiseMin(h)).norm();
    }
    case Shape::Ball:
    case Shape::Capsule: break;
    }
    return local.norm();
}

std::vector<Ball> everyType()
{
    const Eigen::Quaterniond turn(0.9, 0.1, 0.2, 0.3), other(0.5, -0.5, 0.3, 0.6);
    return {Ball{Vec3(0.3, -0.2, 0.1), 0.8, 1.0},
            Ball{Vec3(-0.6, 0.5, 0.2), 0.6, 1.2, Vec3(0.9, -0.4, 0.5)},
            element(Shape::Plane, Vec3(0.8, 0.4, -0.1), 0.5, 1.5, Vec3(1.2, 0.5, 0), other),
            element(Shape::Cube, Vec3(0.1, -0.2, 0.3), 0.4, 1.0, Vec3(0.9, 0.3, 0.6), turn),
            element(Shape::Ellipsoid, Vec3(-0.5, -0.3, -0.4), 0.9, 1.1, Vec3(1.6, 0.7, 0.4), other),
            element(Shape::Cube, Vec3(2, 1, 0), 0.3, -0.6, Vec3(0.2, 0.7, 0.1), other), // negative: the same region
            Ball{Vec3(1, 1, 1), 0.5, -0.8}};
}

// Rays from well outside each element towards points around it, so that some hit and some miss: the entry is
// on the region's boundary, no sample before it is inside, and it is no later than the first sample inside.
TEST(RegionRay, EveryTypeAgainstDenseSamplesAlongTheRay)
{
    std::mt19937 rng(20240611);
    std::uniform_real_distribution<double> unit(-1, 1);
    for (const Ball& b : everyType()) {
        const double reach = b.reach();
        int hits = 0, misses = 0;
        for (int ray = 0; ray < 150; ++ray) {
            Vec3 from(unit(rng), unit(rng), unit(rng));
            from = b.center + 3 * reach * from.normalized();
            const Vec3 aim = b.center + 1.2 * reach * Vec3(unit(rng), unit(rng), unit(rng));
            const Vec3 dir = (aim - from).normalized();
            const double t = rayEntersRegion(from, dir, b);
            const double step = 1e-3 * reach, length = 6 * reach;
            double firstInside = INFINITY;
            for (double s = 0; s < length; s += step)
                if (distanceD(b, from + s * dir) < b.radius) {
                    firstInside = s;
                    break;
                }
            SCOPED_TRACE(testing::Message() << int(b.type()) << " ray " << ray << " t " << t);
            EXPECT_LE(t, firstInside);
            if (std::isfinite(t)) {
                EXPECT_GT(t, firstInside - step - 1e-9);
                EXPECT_NEAR(distanceD(b, from + t * dir), b.radius, 1e-9 * reach);
                EXPECT_LT(distanceD(b, from + (t + 1e-7 * reach) * dir), b.radius);
            }
            (std::isfinite(t) ? hits : misses)++;
        }
        EXPECT_GT(hits, 20) << int(b.type());
        EXPECT_GT(misses, 20) << int(b.type());
    }
}

TEST(RegionRay, AnOriginInsideEntersAtOnceAndARayAwayNever)
{
    for (const Ball& b : everyType()) {
        EXPECT_EQ(rayEntersRegion(b.center, Vec3(0, 0, 1), b), 0.0);
        const Vec3 out = b.center + Vec3(0, 0, 2 * b.reach());
        EXPECT_EQ(rayEntersRegion(out, Vec3(0, 0, 1), b), INFINITY);
        EXPECT_EQ(rayEntersRegion(out, Vec3(1, 0, 0), b), INFINITY);
    }
}

// Entries by hand where the ray runs along a flat part of the region, which a sphere about the centre misses.
TEST(RegionRay, EntriesWorkedOutByHand)
{
    // Along a cube's top, R/2 above it: the rounded edge at x = -(hx + R sqrt(3) / 2).
    const Ball cube = element(Shape::Cube, Vec3(1, 2, 3), 1.0, 1.0, Vec3(2, 0.5, 0.25));
    EXPECT_NEAR(rayEntersRegion(Vec3(-9, 2, 3.75), Vec3(1, 0, 0), cube), 10 - 2 - std::sqrt(3.0) / 2, 1e-12);
    // Down onto a plane's rectangle, and past its corner along z (outside the rectangle by 0.3 in x).
    const Ball plane = element(Shape::Plane, Vec3::Zero(), 0.5, 1.0, Vec3(0.5, 0.3, 0));
    EXPECT_NEAR(rayEntersRegion(Vec3(0.2, 0.1, 5), Vec3(0, 0, -1), plane), 4.5, 1e-12);
    EXPECT_NEAR(rayEntersRegion(Vec3(0.8, 0, 5), Vec3(0, 0, -1), plane), 5 - std::sqrt(0.25 - 0.09), 1e-12);
    EXPECT_EQ(rayEntersRegion(Vec3(1.1, 0, 5), Vec3(0, 0, -1), plane), INFINITY);
    // Turned a quarter about z, the plane's long side lies along y.
    const Ball turned = element(Shape::Plane, Vec3::Zero(), 0.5, 1.0, Vec3(0.5, 0.3, 0),
                                Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitZ())));
    EXPECT_EQ(rayEntersRegion(Vec3(0.8, 0, 5), Vec3(0, 0, -1), turned), INFINITY);
    EXPECT_NEAR(rayEntersRegion(Vec3(0, 0.8, 5), Vec3(0, 0, -1), turned), 5 - std::sqrt(0.25 - 0.09), 1e-12);
    // An ellipsoid along its long axis: R size_x from its centre.
    const Ball ellipsoid = element(Shape::Ellipsoid, Vec3::Zero(), 1.0, 1.0, Vec3(2, 1, 0.5));
    EXPECT_NEAR(rayEntersRegion(Vec3(10, 0, 0), Vec3(-1, 0, 0), ellipsoid), 8, 1e-12);
    EXPECT_NEAR(rayEntersRegion(Vec3(0, 0, 10), Vec3(0, 0, -1), ellipsoid), 9.5, 1e-12);
    // A capsule from the side, and down its axis onto the end cap.
    const Ball capsule{Vec3::Zero(), 0.5, 1.0, Vec3(1, 0, 0)};
    EXPECT_NEAR(rayEntersRegion(Vec3(0.9, 0, 4), Vec3(0, 0, -1), capsule), 3.5, 1e-12);
    EXPECT_NEAR(rayEntersRegion(Vec3(6, 0, 0), Vec3(-1, 0, 0), capsule), 4.5, 1e-12);
}

} // namespace
} // namespace mv
