#include "field/element_frame.h"

#include "scene/scene.h"

namespace mv {

ElementFrame elementFrame(const Ball& ball)
{
    ElementFrame f;
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    Vec3 half = Vec3::Zero();
    switch (ball.type()) {
    case Shape::Ball: break;
    case Shape::Capsule:
        m = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitX(), ball.axis).toRotationMatrix().transpose();
        half.x() = ball.axis.norm();
        break;
    case Shape::Plane:
    case Shape::Cube:
        m = ball.rotation.toRotationMatrix().transpose();
        half = ball.size;
        break;
    case Shape::Ellipsoid:
        m = ball.size.cwiseInverse().asDiagonal() * ball.rotation.toRotationMatrix().transpose();
        break;
    }
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            f.m[3 * r + c] = m(r, c);
        f.half[r] = half[r];
    }
    return f;
}

} // namespace mv
