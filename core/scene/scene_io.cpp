#include "scene/scene_io.h"

#include "graph/duty_coefficients.h"
#include "number_text.h"
#include "scene/scene_json.h"
#include "scene/scene_reader.h"

#include "error.h"
#include "field/kernel.h"
#include "io/atomic_file.h"
#include "io/file_set.h"
#include "scene/npy_file.h"
#include "volume/inclusion.h"
#include "volume/leaf_estimate.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <climits>
#include <cmath>
#include <filesystem>
#include <set>

namespace mv {

using nlohmann::json;

namespace {

void readBalls(const Reader& r, const json& doc, long long version, Scene& scene)
{
    const json& balls = r.require(doc, "", "balls");
    r.expectArray(balls, "balls");
    scene.balls.reserve(balls.size());
    for (size_t i = 0; i < balls.size(); ++i) {
        const std::string path = Reader::index("balls", i);
        const json& b = balls[i];
        r.expectObject(b, path);
        Ball ball;
        ball.center = r.point(r.require(b, path, "center"), path + ".center");
        ball.radius = r.positive(r.require(b, path, "radius"), path + ".radius");
        const json& density = r.require(b, path, "density");
        const double signedDensity = r.finite(density, path + ".density");
        if (signedDensity < 0 && version < kElementVersion)
            r.fail(path + ".density", "a negative element needs \"version\": 3 (this file says version " +
                                          std::to_string(version) + "), got " + density.dump());
        if (const std::string problem = numberProblem(std::fabs(signedDensity), true); !problem.empty())
            r.fail(path + ".density",
                   (signedDensity < 0 ? "its magnitude " : "") + problem + ", got " + density.dump());
        ball.density = signedDensity;
        if (auto a = b.find("axis"); a != b.end()) {
            if (version < kCapsuleVersion)
                r.fail(path + ".axis", "a capsule's axis needs \"version\": 2 (this file says version " +
                                           std::to_string(version) + ")");
            ball.axis = r.point(*a, path + ".axis");
            if (const std::string problem = axisProblem(ball.axis); !problem.empty())
                r.fail(path + ".axis", problem);
        }
        readElement(r, b, path, version, ball);
        scene.balls.push_back(ball);
    }
}

Track readTrack(const Reader& r, const json& t, const std::string& path, size_t ballCount, long long version)
{
    r.expectObject(t, path);
    Track track;
    const long long ball = r.integer(r.require(t, path, "ball"), path + ".ball");
    if (ball < 0 || size_t(ball) >= ballCount)
        r.fail(path + ".ball", "ball " + std::to_string(ball) + " is out of range (the scene has " +
                                   std::to_string(ballCount) + " balls)");
    track.ball = int(ball);
    const json& keys = r.require(t, path, "keys");
    r.expectArray(keys, path + ".keys");
    if (keys.empty())
        r.fail(path + ".keys", "must hold at least one key");
    for (size_t k = 0; k < keys.size(); ++k) {
        const std::string kp = Reader::index(path + ".keys", k);
        r.expectObject(keys[k], kp);
        TrackKey key;
        const long long frame = r.integer(r.require(keys[k], kp, "frame"), kp + ".frame");
        const std::optional<int> previous =
            track.keys.empty() ? std::nullopt : std::optional<int>(track.keys.back().frame);
        if (const std::string problem = keyFrameProblem(frame, previous); !problem.empty())
            r.fail(kp + ".frame", problem);
        key.frame = int(frame);
        key.center = r.point(r.require(keys[k], kp, "center"), kp + ".center");
        readKeyRotation(r, keys[k], kp, version, key);
        if (k > 0 && key.rotation.has_value() != track.keys.front().rotation.has_value())
            r.fail(kp + ".rotation", "every key of a track has a rotation, or none has");
        track.keys.push_back(key);
    }
    return track;
}

// animation.positions: a .npy beside the scene (a relative path is the scene file's folder's), read in place.
void readPositions(const Reader& r, const json& a, const std::string& source, Scene& scene)
{
    const std::string spelled = r.string(a["positions"], "animation.positions");
    if (a.contains("tracks"))
        r.fail("animation.tracks", "a scene with positions has no tracks: the positions place every ball");
    std::filesystem::path file(spelled);
    if (file.is_relative())
        file = std::filesystem::path(source).parent_path() / file;
    try {
        usePositions(scene, readPositionsNpy(file.string()), file.string());
    } catch (const InputError& e) {
        r.fail("animation.positions", e.what());
    }
    if (auto f = a.find("frames"); f != a.end() && r.integer(*f, "animation.frames") != scene.animation.frames)
        r.fail("animation.frames",
               "is " + f->dump() + ", but the positions hold " + std::to_string(scene.animation.frames) + " frames");
}

void readAnimation(const Reader& r, const json& doc, const std::string& source, long long version, Scene& scene)
{
    auto it = doc.find("animation");
    if (it == doc.end())
        return;
    const json& a = *it;
    r.expectObject(a, "animation");
    if (a.contains("positions"))
        return readPositions(r, a, source, scene);
    if (auto f = a.find("frames"); f != a.end()) {
        const long long frames = r.integer(*f, "animation.frames");
        if (const std::string problem = frameCountProblem(frames); !problem.empty())
            r.fail("animation.frames", problem + ", got " + f->dump());
        scene.animation.frames = int(frames);
    }
    if (auto t = a.find("tracks"); t != a.end()) {
        r.expectArray(*t, "animation.tracks");
        std::set<int> seen;
        for (size_t k = 0; k < t->size(); ++k) {
            const std::string path = Reader::index("animation.tracks", k);
            Track track = readTrack(r, (*t)[k], path, scene.balls.size(), version);
            if (!seen.insert(track.ball).second)
                r.fail(path + ".ball", "ball " + std::to_string(track.ball) + " already has a track");
            scene.animation.tracks.push_back(std::move(track));
        }
    }
}

PreserveMode readMode(const Reader& r, const json& v)
{
    const std::string mode = r.string(v, "preserve.mode");
    if (const auto m = fromString<PreserveMode>(mode))
        return *m;
    r.fail("preserve.mode", "must be " + enumList<PreserveMode>() + ", got \"" + mode + "\"");
}

void readPreserve(const Reader& r, const json& doc, Scene& scene)
{
    auto it = doc.find("preserve");
    if (it == doc.end())
        return;
    const json& p = *it;
    r.expectObject(p, "preserve");
    if (auto m = p.find("mode"); m != p.end())
        scene.preserve.mode = readMode(r, *m);
    if (auto c = p.find("coefficients"); c != p.end()) {
        r.expectArray(*c, "preserve.coefficients");
        std::vector<double> coefficients;
        for (size_t s = 0; s < c->size(); ++s)
            coefficients.push_back(r.finite((*c)[s], Reader::index("preserve.coefficients", s)));
        if (const auto problem = coefficientProblem(coefficients)) {
            if (coefficients.empty())
                r.fail("preserve.coefficients", problem->reason);
            // A negative value is quoted; c_0 = 0 is named by the reason itself.
            const bool negative = coefficients[problem->index] < 0;
            r.fail(Reader::index("preserve.coefficients", problem->index),
                   problem->reason + (negative ? ", got " + (*c)[problem->index].dump() : ""));
        }
        scene.preserve.coefficients = std::move(coefficients);
    }
    if (auto t = p.find("tolerance"); t != p.end())
        scene.preserve.tolerance = r.positive(*t, "preserve.tolerance");
}

// The window's settings (WindowSettings); a name that is no criterion or leaf rule is refused as the command
// line refuses it.
void readWindow(const Reader& r, const json& doc, Scene& scene)
{
    auto it = doc.find("window");
    if (it == doc.end())
        return;
    const json& w = *it;
    r.expectObject(w, "window");
    WindowSettings settings;
    if (auto d = w.find("octree_depth"); d != w.end()) {
        const long long depth = r.integer(*d, "window.octree_depth");
        if (depth < 1 || depth > kMostOctreeDepth)
            r.fail("window.octree_depth", "must be 1 to " + std::to_string(kMostOctreeDepth) + ", got " + d->dump());
        settings.octreeDepth = int(depth);
    }
    if (auto c = w.find("criterion"); c != w.end()) {
        settings.criterion = r.string(*c, "window.criterion");
        if (!fromString<Criterion>(settings.criterion))
            r.fail("window.criterion", "must be " + enumList<Criterion>() + ", got " + c->dump());
    }
    if (auto l = w.find("leaf"); l != w.end()) {
        settings.leaf = r.string(*l, "window.leaf");
        if (!fromString<LeafRule>(settings.leaf))
            r.fail("window.leaf", "must be " + enumList<LeafRule>() + ", got " + l->dump());
    }
    if (auto e = w.find("volume_rel_error"); e != w.end())
        settings.volumeRelError = r.positive(*e, "window.volume_rel_error");
    scene.window = settings;
}

} // namespace

Scene parseScene(const std::string& text, const std::string& sourceName)
{
    const json doc = parseJson(text, sourceName);
    const Reader r(sourceName);
    r.expectObject(doc, "");
    Scene scene;
    const std::string format = r.string(r.require(doc, "", "format"), "format");
    if (format != "metavol-scene")
        r.fail("format", "must be \"metavol-scene\", got \"" + format + "\"");
    const long long version = r.integer(r.require(doc, "", "version"), "version");
    if (version < 1 || version > kElementVersion)
        r.fail("version",
               "unsupported version " + std::to_string(version) + " (this program reads versions 1, 2 and 3)");
    if (auto n = doc.find("name"); n != doc.end())
        scene.name = r.string(*n, "name");
    scene.kernel = r.string(r.require(doc, "", "kernel"), "kernel");
    if (!findKernel(scene.kernel))
        r.fail("kernel", "unknown kernel \"" + scene.kernel + "\" (known: " + kernelNames() + ")");
    scene.threshold = r.positive(r.require(doc, "", "threshold"), "threshold");
    readBalls(r, doc, version, scene);
    readAnimation(r, doc, sourceName, version, scene);
    readPreserve(r, doc, scene);
    readWindow(r, doc, scene);
    return scene;
}

std::string frameCountProblem(long long frames)
{
    return frames < 1 || frames > kMaxFrames ? "must be an integer >= 1 (and at most 100000000)" : "";
}

std::string keyFrameProblem(long long frame, std::optional<int> previous)
{
    if (frame < 0 || frame > kMaxFrames)
        return "must be between 0 and 100000000, got " + std::to_string(frame);
    if (previous && frame <= *previous)
        return "frames must be strictly increasing: " + std::to_string(frame) + " follows " + std::to_string(*previous);
    return {};
}

std::string axisProblem(const Vec3& axis)
{
    // 1 / |a|^2 must stay a finite double; a zero axis is an ordinary ball.
    if (axis != Vec3::Zero() && !(axis.norm() >= kMinPositive))
        return "must be [0, 0, 0] or at least " + human(kMinPositive) + " long";
    return {};
}

std::string numberProblem(double value, bool positive)
{
    if (!std::isfinite(value))
        return "must be finite";
    if (std::fabs(value) > kMaxMagnitude)
        return "must be at most " + human(kMaxMagnitude) + " in magnitude";
    if (positive && !(value > 0))
        return "must be > 0";
    if (positive && value < kMinPositive)
        return "must be at least " + human(kMinPositive);
    return {};
}

Scene readScene(const std::string& path)
{
    return parseScene(readWholeFile(path, kMaxSceneBytes, "a scene file"), path);
}

namespace {

json pointJson(const Vec3& p)
{
    return json::array({p.x(), p.y(), p.z()});
}

} // namespace

std::string sceneToJson(const Scene& scene, const std::string& positionsFile)
{
    json doc;
    doc["format"] = "metavol-scene";
    // The oldest version that holds the scene, so that older readers still read every scene they could.
    const bool elements = scene.needsElements();
    doc["version"] = elements ? kElementVersion : scene.hasCapsules() ? kCapsuleVersion : 1;
    if (!scene.name.empty())
        doc["name"] = scene.name;
    doc["kernel"] = scene.kernel;
    doc["threshold"] = scene.threshold;
    json balls = json::array();
    for (const Ball& b : scene.balls) {
        json ball = {{"center", pointJson(b.center)}, {"radius", b.radius}, {"density", b.density}};
        if (b.isCapsule())
            ball["axis"] = pointJson(b.axis);
        if (elements)
            writeElement(b, ball);
        balls.push_back(std::move(ball));
    }
    doc["balls"] = std::move(balls);
    if (const auto& p = scene.animation.positions) {
        if (p->file().empty() && positionsFile.empty())
            throw InputError("animation.positions: the positions are an array in memory, not a file; save the "
                             "scene to a file, which writes them beside it, or write them with numpy.save");
        const std::string file =
            !positionsFile.empty() ? positionsFile : std::filesystem::absolute(p->file()).lexically_normal().string();
        doc["animation"] = {{"frames", scene.animation.frames}, {"positions", file}};
    } else if (scene.animation.frames > 1 || !scene.animation.tracks.empty()) {
        json tracks = json::array();
        for (const Track& t : scene.animation.tracks) {
            json keys = json::array();
            for (const TrackKey& k : t.keys) {
                json key = {{"frame", k.frame}, {"center", pointJson(k.center)}};
                if (k.rotation)
                    key["rotation"] = {k.rotation->w(), k.rotation->x(), k.rotation->y(), k.rotation->z()};
                keys.push_back(std::move(key));
            }
            tracks.push_back({{"ball", t.ball}, {"keys", std::move(keys)}});
        }
        doc["animation"] = {{"frames", scene.animation.frames}, {"tracks", std::move(tracks)}};
    }
    doc["preserve"] = {{"mode", toString(scene.preserve.mode)},
                       {"coefficients", scene.preserve.coefficients},
                       {"tolerance", scene.preserve.tolerance}};
    if (const auto& w = scene.window)
        doc["window"] = {{"octree_depth", w->octreeDepth},
                         {"criterion", w->criterion},
                         {"leaf", w->leaf},
                         {"volume_rel_error", w->volumeRelError}};
    // Compact balls keep large scenes small; two-space indentation keeps small ones readable.
    return doc.dump(scene.balls.size() > 200 ? -1 : 2) + "\n";
}

void writeScene(const Scene& scene, const std::string& path)
{
    const auto& positions = scene.animation.positions;
    if (!positions || !positions->file().empty())
        return writeFileAtomically(path, sceneToJson(scene));
    std::filesystem::path npy(path);
    npy.replace_extension(".positions.npy");
    FileToWrite array{npy.string(), [positions, target = npy.string()](const std::string& file) {
                          writePositionsNpy(*positions, file, target);
                      }};
    writeFilesTogether({fileWithContent(path, sceneToJson(scene, npy.filename().string())), std::move(array)});
}

} // namespace mv
