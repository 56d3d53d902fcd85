#include "scene/scene_reader.h"

#include "number_text.h"

#include <limits>

namespace mv {

using nlohmann::json;

namespace {

// How far a written rotation's norm may be from 1: Blender's quaternions, printed to 7 digits, are within it.
constexpr double kUnitTolerance = 1e-6;

[[noreturn]] void needsVersion3(const Reader& r, const std::string& path, long long version)
{
    r.fail(path, "needs \"version\": 3 (this file says version " + std::to_string(version) + ")");
}

Eigen::Quaterniond readRotation(const Reader& r, const json& v, const std::string& path)
{
    if (!v.is_array() || v.size() != 4)
        r.fail(path, "must be a unit quaternion [w, x, y, z]: an array of four numbers");
    double q[4];
    for (size_t k = 0; k < 4; ++k)
        q[k] = r.finite(v[k], Reader::index(path, k));
    Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
    const double norm = rotation.norm();
    if (!(std::fabs(norm - 1) <= kUnitTolerance))
        r.fail(path, "must be a unit quaternion, but its norm is " + exactNumber(norm));
    // Normalised only when off by more than rounding, so that what MetaVol writes reads back to the bit.
    return std::fabs(norm - 1) <= 4 * std::numeric_limits<double>::epsilon() ? rotation : rotation.normalized();
}

Shape readType(const Reader& r, const json& v, const std::string& path)
{
    const std::string name = r.string(v, path);
    if (const auto shape = fromString<Shape>(name))
        return *shape;
    r.fail(path, "must be " + enumList<Shape>() + ", got \"" + name + "\"");
}

Vec3 readSize(const Reader& r, const json& v, const std::string& path, Shape type)
{
    Vec3 size = r.point(v, path);
    for (int k = 0; k < 3; ++k) {
        if (size[k] < 0)
            r.fail(Reader::index(path, size_t(k)), "must be >= 0, got " + v[size_t(k)].dump());
        if (type == Shape::Ellipsoid)
            if (const std::string problem = numberProblem(size[k], true); !problem.empty())
                r.fail(Reader::index(path, size_t(k)), "an ellipsoid's stretch " + problem);
    }
    return size;
}

} // namespace

void readElement(const Reader& r, const json& b, const std::string& path, long long version, Ball& ball)
{
    const auto type = b.find("type"), size = b.find("size"), rotation = b.find("rotation");
    if (version < kElementVersion) {
        for (const auto& [it, key] :
             {std::pair{type, "type"}, std::pair{size, "size"}, std::pair{rotation, "rotation"}})
            if (it != b.end())
                needsVersion3(r, path + "." + key, version);
        return;
    }
    const Shape shape =
        type != b.end() ? readType(r, *type, path + ".type") : (ball.isCapsule() ? Shape::Capsule : Shape::Ball);
    if (rotation != b.end())
        ball.rotation = readRotation(r, *rotation, path + ".rotation");
    if (shape == Shape::Ball) {
        if (ball.isCapsule())
            r.fail(path + ".axis", "a ball of type \"ball\" has no axis; a capsule is of type \"capsule\"");
        return;
    }
    if (shape == Shape::Capsule) {
        if (ball.isCapsule() == (size != b.end()))
            r.fail(path, "a capsule needs its \"axis\" or its \"size\" (with its rotation), not both and not neither");
        if (!ball.isCapsule()) {
            const Vec3 s = readSize(r, *size, path + ".size", shape);
            if (!(s.x() >= kMinPositive))
                r.fail(path + ".size[0]", "a capsule's half length must be at least " + exactNumber(kMinPositive));
            ball.axis = ball.rotation * Vec3(s.x(), 0, 0);
        }
        return;
    }
    if (ball.isCapsule())
        r.fail(path + ".axis", "only a capsule has an axis; a " + std::string(toString(shape)) + " has a size");
    if (size == b.end())
        r.fail(path + ".size", "missing required key (a " + std::string(toString(shape)) + " needs its size)");
    ball.shape = shape;
    ball.size = readSize(r, *size, path + ".size", shape);
    if (shape == Shape::Plane)
        ball.size.z() = 0;
}

void readKeyRotation(const Reader& r, const json& k, const std::string& path, long long version, TrackKey& key)
{
    const auto rotation = k.find("rotation");
    if (rotation == k.end())
        return;
    if (version < kElementVersion)
        needsVersion3(r, path + ".rotation", version);
    key.rotation = readRotation(r, *rotation, path + ".rotation");
}

void writeElement(const Ball& ball, json& out)
{
    const Shape type = ball.type();
    out["type"] = toString(type);
    if (type != Shape::Ball && type != Shape::Capsule)
        out["size"] = {ball.size.x(), ball.size.y(), ball.size.z()};
    const Eigen::Quaterniond& q = ball.rotation;
    if (type != Shape::Ball && (type != Shape::Capsule || q.coeffs() != Eigen::Quaterniond::Identity().coeffs()))
        out["rotation"] = {q.w(), q.x(), q.y(), q.z()};
}

} // namespace mv
