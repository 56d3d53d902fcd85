#pragma once
// A reference volume for the tests that shares no code with the engine: no octree, no inclusion, no kernel
// code of core/. It integrates, over (x, y), the length of {z : F(x, y, z) > 0} along the vertical ray, and
// finds that length from the ray's roots, exact to rounding.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mv::oracle {

// A ball as the oracle reads it: plain numbers. A capsule has a nonzero half axis: its skeleton is the
// segment center +- halfAxis and its field a function of the distance to that segment.
struct OracleBall {
    std::array<double, 3> center{};
    double radius = 1;
    double density = 1;
    std::array<double, 3> halfAxis{};
};

struct OracleScene {
    std::string kernel; // murakami, wyvill, nishimura or blender; the formulas are the oracle's own
    double threshold = 0.25;
    std::vector<OracleBall> balls;
};

struct OracleResult {
    double volume = 0;
    double errorEstimate = 0; // the quadrature's own estimate of its absolute error (conservative)
    uint64_t rays = 0;        // rays cast
};

// Volume of {F > 0}, F(p) = sum_i q_i f(d_i(p) / R_i) - T0. Each ray's length comes from its roots, found
// between the points where some term changes formula and polished to rounding. The length is integrated
// over y by adaptive Gauss-Kronrod (7-15) between the y where a ball's shadow begins or ends, with the
// silhouettes (where the ray touches the surface and two roots meet) located by bisection on the root count
// and their square-root behaviour removed by the substitution y = y_s +- t^2; then over x the same way.
// relTolerance bounds the quadrature's estimated error relative to the volume.
OracleResult rayVolume(const OracleScene& scene, double relTolerance);

// The length of {z : F(x, y, z) > 0}, and the number of roots along that ray: the oracle's building block.
struct RayLength {
    double length = 0;
    int roots = 0;
    double maxBound = 0; // an upper bound of F's largest value along the ray
};
RayLength rayLength(const OracleScene& scene, double x, double y);

} // namespace mv::oracle
