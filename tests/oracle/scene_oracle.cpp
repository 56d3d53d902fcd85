#include "oracle/scene_oracle.h"

namespace mv::oracle {

namespace {

// The element's type in the oracle's words. Asked shape by shape: a ball with an axis is a capsule, and
// any other shape the engine may add for capsules is one too.
ElementType elementType(const Ball& b)
{
    if (b.shape == Shape::Plane)
        return ElementType::Plane;
    if (b.shape == Shape::Ellipsoid)
        return ElementType::Ellipsoid;
    if (b.shape == Shape::Cube)
        return ElementType::Cube;
    if (b.shape == Shape::Ball && b.axis == Vec3::Zero())
        return ElementType::Ball;
    return ElementType::Capsule;
}

} // namespace

OracleScene oracleScene(const std::string& kernel, double threshold, const std::vector<Ball>& balls)
{
    OracleScene out;
    out.kernel = kernel;
    out.threshold = threshold;
    for (const Ball& b : balls) {
        OracleBall o;
        o.center = {b.center.x(), b.center.y(), b.center.z()};
        o.radius = b.radius;
        o.density = b.density;
        o.halfAxis = {b.axis.x(), b.axis.y(), b.axis.z()};
        o.type = elementType(b);
        o.size = {b.size.x(), b.size.y(), b.size.z()};
        o.rotation = {b.rotation.w(), b.rotation.x(), b.rotation.y(), b.rotation.z()};
        out.balls.push_back(o);
    }
    return out;
}

OracleScene oracleScene(const Scene& scene, int frame)
{
    return oracleScene(scene.kernel, scene.threshold, scene.ballsAtFrame(frame));
}

} // namespace mv::oracle
