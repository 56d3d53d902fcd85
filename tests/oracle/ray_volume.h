#pragma once
// A reference volume for the tests that shares no code with the engine: no octree, no inclusion, no kernel
// code of core/. It integrates, over (x, y), the length of {z : F(x, y, z) > 0} along the vertical ray, and
// finds that length from the ray's roots, exact to rounding.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mv::oracle {

// Blender's metaball element types (MetaElem.type), each a skeleton the distance D is measured to.
enum class ElementType { Ball, Capsule, Plane, Ellipsoid, Cube };

// An element as the oracle reads it: plain numbers. Its term is density * f(D^2 / radius^2), D measured in
// the element's frame p' = rotation^T (p - center), as Blender's densfunc does:
//   ball: |p'|;  capsule: distance to the segment (-sx, 0, 0)..(sx, 0, 0);  plane: distance to the rectangle
//   [-sx, sx] x [-sy, sy] x {0};  cube: distance to the box [-s, s];  ellipsoid: |(p'x / sx, p'y / sy, p'z / sz)|.
// A nonzero halfAxis makes a ball or capsule the capsule whose skeleton is the world segment
// center +- halfAxis (the scene format's version 2 form); its size and rotation are then not read. A negative
// density is a negative element: it carves.
struct OracleBall {
    std::array<double, 3> center{};
    double radius = 1;
    double density = 1;
    std::array<double, 3> halfAxis{};
    ElementType type = ElementType::Ball;
    std::array<double, 3> size{};               // sx, sy, sz: half sizes, or an ellipsoid's stretches (> 0)
    std::array<double, 4> rotation{1, 0, 0, 0}; // a unit quaternion w, x, y, z; local axis k is R e_k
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

// Volume of {F > 0}, F(p) = sum_i q_i f(D_i(p)^2 / R_i^2) - T0. Each ray's length comes from its roots, found
// between the points where some term changes formula and polished to rounding. The length is integrated
// over y by adaptive Gauss-Kronrod (7-15) between the y where an element's shadow begins or ends, with the
// silhouettes (where the ray touches the surface and two roots meet) located by bisection on the root count
// and their square-root behaviour removed by the substitution y = y_s +- t^2; then over x the same way.
// relTolerance bounds the quadrature's estimated error relative to the volume.
OracleResult rayVolume(const OracleScene& scene, double relTolerance);

// The length of {z : F(x, y, z) > 0}, and the number of roots along that ray: the oracle's building block.
struct RayLength {
    double length = 0;
    int roots = 0;
    double maxBound = 0;      // an upper bound of F's largest value along the ray, from every term
    double positiveBound = 0; // the same from the positive terms alone (the negative ones only lower F)
};
RayLength rayLength(const OracleScene& scene, double x, double y);

} // namespace mv::oracle
