#pragma once
#include "error.h"
#include "scene/scene.h"
#include "scene/scene_io.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <climits>
#include <cmath>
#include <string>

namespace mv {

// Reads values out of the parsed document and names the offending key on any failure.
class Reader {
public:
    explicit Reader(std::string source) : source_(std::move(source)) {}

    using json = nlohmann::json;

    [[noreturn]] void fail(const std::string& path, const std::string& reason) const
    {
        throw InputError(source_ + ": " + (path.empty() ? std::string("(top level)") : path) + ": " + reason);
    }

    const json& require(const json& obj, const std::string& parent, const char* key) const
    {
        auto it = obj.find(key);
        if (it == obj.end())
            fail(join(parent, key), "missing required key");
        return *it;
    }

    static std::string join(const std::string& parent, const std::string& key)
    {
        return parent.empty() ? key : parent + "." + key;
    }

    static std::string index(const std::string& parent, size_t i) { return parent + "[" + std::to_string(i) + "]"; }

    void expectObject(const json& v, const std::string& path) const
    {
        if (!v.is_object())
            fail(path, "must be an object, not " + describe(v));
    }

    void expectArray(const json& v, const std::string& path) const
    {
        if (!v.is_array())
            fail(path, "must be an array, not " + describe(v));
    }

    // A value as a message may quote it: numbers, short strings, or else the type.
    static std::string describe(const json& v)
    {
        if (v.is_number() || v.is_boolean() || v.is_null())
            return v.dump();
        if (v.is_string() && v.get_ref<const std::string&>().size() <= 40)
            return "the string " + v.dump();
        return std::string(v.is_array() || v.is_object() ? "an " : "a ") + v.type_name();
    }

    double finite(const json& v, const std::string& path) const
    {
        if (v.is_string()) {
            const std::string& s = v.get_ref<const std::string&>();
            std::string lower;
            for (char c : s)
                lower += char(std::tolower((unsigned char)c));
            if (lower == "nan" || lower == "inf" || lower == "infinity" || lower == "-inf" || lower == "-infinity" ||
                lower == "+inf" || lower == "+infinity" || lower == "-nan")
                fail(path, "must be a finite number, not the string " + v.dump() + " (JSON has no NaN or Infinity)");
        }
        if (!v.is_number())
            fail(path, "must be a number, not " + describe(v));
        return checked(v, path, false);
    }

    double positive(const json& v, const std::string& path) const
    {
        finite(v, path);
        return checked(v, path, true);
    }

    double checked(const json& v, const std::string& path, bool positive) const
    {
        const double d = v.get<double>();
        if (const std::string problem = numberProblem(d, positive); !problem.empty())
            fail(path, problem + (std::isfinite(d) ? ", got " + v.dump() : ""));
        return d;
    }

    long long integer(const json& v, const std::string& path) const
    {
        if (v.is_number_unsigned() && v.get<json::number_unsigned_t>() > json::number_unsigned_t(LLONG_MAX))
            fail(path, "must be an integer, got " + v.dump() + ", which is far too large");
        if (v.is_number_integer())
            return v.get<long long>();
        if (v.is_number_float()) {
            const double d = v.get<double>();
            if (std::isfinite(d) && std::floor(d) == d && std::fabs(d) < 9e15)
                return (long long)d;
        }
        fail(path, "must be an integer, got " + describe(v));
    }

    std::string string(const json& v, const std::string& path) const
    {
        if (!v.is_string())
            fail(path, "must be a string, not " + describe(v));
        return v.get<std::string>();
    }

    Vec3 point(const json& v, const std::string& path) const
    {
        if (!v.is_array() || v.size() != 3)
            fail(path, "must be an array of three numbers");
        return Vec3(finite(v[0], index(path, 0)), finite(v[1], index(path, 1)), finite(v[2], index(path, 2)));
    }

private:
    std::string source_;
};

// The format versions that introduced a ball's half-axis (capsules), and Blender's other element types,
// negative elements and turning keys.
constexpr long long kCapsuleVersion = 2;
constexpr long long kElementVersion = 3;

// A version 3 ball's members beyond version 2's (type, size, rotation, a negative density), read into ball,
// whose centre, radius and axis are read already; path names the ball in messages.
void readElement(const Reader& r, const nlohmann::json& b, const std::string& path, long long version, Ball& ball);
// A key's rotation (version 3), into key.
void readKeyRotation(const Reader& r, const nlohmann::json& k, const std::string& path, long long version,
                     TrackKey& key);
// The ball's version 3 members, added to its JSON object: type, size and rotation (a capsule's only when it is
// not the identity, since its axis is written already).
void writeElement(const Ball& ball, nlohmann::json& out);

} // namespace mv
