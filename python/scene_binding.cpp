// metavol.Scene: a scene file's content, built from NumPy arrays or read from a file.
#include "arrays.h"
#include "bindings.h"

#include "enum_names.h"
#include "scene/scene_arrays.h"
#include "scene/scene_io.h"

#include <pybind11/stl.h>

namespace py = pybind11;

namespace mv::python {

namespace {

template <typename E>
E enumArgument(const std::string& text, const char* name)
{
    if (const auto v = fromString<E>(text))
        return *v;
    throw py::value_error(std::string(name) + ": must be " + enumList<E>() + ", got \"" + text + "\"");
}

// tracks=[(ball, frames (K,), centers (K, 3)), ...], the scene file's tracks as arrays.
std::vector<Track> tracksOf(const py::handle& obj)
{
    std::vector<Track> tracks;
    if (obj.is_none())
        return tracks;
    for (const py::handle item : obj) {
        const auto entry = py::reinterpret_borrow<py::sequence>(item);
        const std::string name = "tracks[" + std::to_string(tracks.size()) + "]";
        if (entry.size() != 3)
            throw py::value_error(name + ": must be (ball, frames, centers)");
        Track t;
        t.ball = entry[0].cast<int>();
        const DoubleArray frames = doubleArray(entry[1], (name + ".frames").c_str(), 1);
        const DoubleArray centers = doubleArray(entry[2], (name + ".centers").c_str(), 2, 3);
        if (centers.shape(0) != frames.shape(0))
            throw py::value_error(name + ": " + std::to_string(frames.shape(0)) + " frames but " +
                                  std::to_string(centers.shape(0)) + " centers");
        for (py::ssize_t k = 0; k < frames.shape(0); ++k) {
            const double f = frames.at(k);
            if (f != double((long long)f))
                throw py::value_error(name + ".frames[" + std::to_string(k) + "]: must be an integer");
            t.keys.push_back(
                {int(std::clamp(f, -1.0, 2e9)), Vec3(centers.at(k, 0), centers.at(k, 1), centers.at(k, 2))});
        }
        tracks.push_back(std::move(t));
    }
    return tracks;
}

// A per-ball array, or one number for every ball.
DoubleArray perBall(const py::handle& obj, const char* name, size_t balls)
{
    py::array a = py::array::ensure(obj);
    if (a && a.ndim() == 0)
        return doubleArray(py::module_::import("numpy").attr("full")(balls, obj), name, 1);
    DoubleArray d = doubleArray(obj, name, 1);
    if (size_t(d.shape(0)) != balls)
        throw py::value_error(std::string(name) + ": must have shape (" + std::to_string(balls) +
                              ",) like centers, got " + shapeText(d));
    return d;
}

Scene makeScene(const py::handle& centers, const py::handle& radii, const py::handle& densities,
                const std::string& kernel, double threshold, const py::handle& axes, const std::string& name,
                int frames, const py::handle& tracks, const py::handle& positions, const std::string& mode,
                std::vector<double> coefficients, double tolerance)
{
    const DoubleArray c = doubleArray(centers, "centers", 2, 3);
    const size_t n = size_t(c.shape(0));
    const DoubleArray r = perBall(radii, "radii", n), q = perBall(densities, "densities", n);
    DoubleArray a;
    if (!axes.is_none()) {
        a = doubleArray(axes, "axes", 2, 3);
        if (size_t(a.shape(0)) != n)
            throw py::value_error("axes: must have shape (" + std::to_string(n) + ", 3) like centers, got " +
                                  shapeText(a));
    }
    SceneArrays arrays;
    arrays.balls = n;
    arrays.centers = c.data();
    arrays.radii = r.data();
    arrays.densities = q.data();
    arrays.axes = axes.is_none() ? nullptr : a.data();
    arrays.name = name;
    arrays.kernel = kernel;
    arrays.threshold = threshold;
    arrays.frames = frames;
    arrays.tracks = tracksOf(tracks);
    arrays.preserve = {enumArgument<PreserveMode>(mode, "mode"), std::move(coefficients), tolerance};
    Scene scene = sceneFromArrays(arrays);
    if (!positions.is_none()) {
        if (!arrays.tracks.empty())
            throw py::value_error("tracks: a scene with positions has no tracks: the positions place every ball");
        usePositions(scene, positionsOf(positions, "positions"), "positions");
    }
    return scene;
}

py::array_t<double> ballColumn(const Scene& s, double Ball::*member)
{
    std::vector<double> v(s.balls.size());
    for (size_t i = 0; i < v.size(); ++i)
        v[i] = s.balls[i].*member;
    return arrayOf(std::move(v), {py::ssize_t(s.balls.size())});
}

py::array_t<double> ballPoints(const std::vector<Ball>& balls, Vec3 Ball::*member)
{
    std::vector<double> v(balls.size() * 3);
    for (size_t i = 0; i < balls.size(); ++i)
        for (int k = 0; k < 3; ++k)
            v[3 * i + size_t(k)] = (balls[i].*member)[k];
    return arrayOf(std::move(v), {py::ssize_t(balls.size()), 3});
}

// Every element's rotation as (N, 4) rows w, x, y, z.
py::array_t<double> ballRotations(const std::vector<Ball>& balls)
{
    std::vector<double> v(balls.size() * 4);
    for (size_t i = 0; i < balls.size(); ++i) {
        const Eigen::Quaterniond& q = balls[i].rotation;
        const double row[4] = {q.w(), q.x(), q.y(), q.z()};
        std::copy(row, row + 4, v.begin() + std::ptrdiff_t(4 * i));
    }
    return arrayOf(std::move(v), {py::ssize_t(balls.size()), 4});
}

py::list ballTypes(const std::vector<Ball>& balls)
{
    py::list out;
    for (const Ball& b : balls)
        out.append(toString(b.type()));
    return out;
}

py::list tracksList(const Scene& s)
{
    py::list out;
    for (const Track& t : s.animation.tracks) {
        std::vector<int64_t> frames;
        std::vector<double> centers;
        for (const TrackKey& k : t.keys) {
            frames.push_back(k.frame);
            centers.insert(centers.end(), {k.center.x(), k.center.y(), k.center.z()});
        }
        const auto keys = py::ssize_t(t.keys.size());
        out.append(py::make_tuple(t.ball, arrayOf(std::move(frames), {keys}), arrayOf(std::move(centers), {keys, 3})));
    }
    return out;
}

std::string sceneRepr(const Scene& s)
{
    return "<metavol.Scene " + (s.name.empty() ? std::string() : "\"" + s.name + "\" ") +
           std::to_string(s.balls.size()) + " balls, " + s.kernel + ", T0 " + std::to_string(s.threshold) + ", " +
           std::to_string(s.animation.frames) + " frame(s)" + (s.animation.positions ? " from positions" : "") + ">";
}

} // namespace

void checkFrame(const Scene& scene, int frame)
{
    if (frame < 0 || frame >= scene.animation.frames)
        throw py::value_error("frame: " + std::to_string(frame) + " is not a frame of the scene, which has " +
                              std::to_string(scene.animation.frames) + " frame(s), 0 to " +
                              std::to_string(scene.animation.frames - 1));
}

void bindScene(py::module_& m)
{
    const PreserveSettings defaults;
    py::class_<Scene>(m, "Scene", "A MetaVol scene: balls, kernel, threshold, animation and preserve settings.")
        .def(py::init(&makeScene), py::arg("centers"), py::arg("radii"), py::arg("densities"),
             py::arg("kernel") = "murakami", py::arg("threshold") = 0.25, py::arg("axes") = py::none(),
             py::arg("name") = "", py::arg("frames") = 1, py::arg("tracks") = py::none(),
             py::arg("positions") = py::none(), py::arg("mode") = toString(defaults.mode),
             py::arg("coefficients") = defaults.coefficients, py::arg("tolerance") = defaults.tolerance,
             "A scene from arrays: centers (N, 3), radii and densities (N,) or one number each, axes (N, 3) "
             "for capsules, tracks [(ball, frames (K,), centers (K, 3)), ...] or positions (frames, N, 3).")
        .def_static("load", &readScene, py::arg("path"), "Reads a metavol-scene file (docs/scene-format.md).")
        .def(
            "save", [](const Scene& s, const std::string& path) { writeScene(s, path); }, py::arg("path"),
            "Writes the scene as a metavol-scene file, atomically.")
        .def(
            "to_json", [](const Scene& s) { return sceneToJson(s); }, "The scene file's text.")
        .def("__len__", [](const Scene& s) { return s.balls.size(); })
        .def("__repr__", &sceneRepr)
        .def_property_readonly("centers", [](const Scene& s) { return ballPoints(s.balls, &Ball::center); })
        .def_property_readonly("radii", [](const Scene& s) { return ballColumn(s, &Ball::radius); })
        .def_property_readonly("densities", [](const Scene& s) { return ballColumn(s, &Ball::density); })
        .def_property_readonly("axes", [](const Scene& s) { return ballPoints(s.balls, &Ball::axis); })
        .def_property_readonly(
            "types", [](const Scene& s) { return ballTypes(s.balls); },
            "Each element's type: ball, capsule, plane, ellipsoid or cube (a negative one has a negative density).")
        .def_property_readonly(
            "sizes", [](const Scene& s) { return ballPoints(s.balls, &Ball::size); },
            "(N, 3): a plane's and cube's half sizes, an ellipsoid's stretch; 0 for balls and capsules.")
        .def_property_readonly(
            "rotations", [](const Scene& s) { return ballRotations(s.balls); },
            "(N, 4): each element's rotation as a unit quaternion w, x, y, z.")
        .def_readonly("name", &Scene::name)
        .def_readonly("kernel", &Scene::kernel)
        .def_readonly("threshold", &Scene::threshold)
        .def_property_readonly("frames", [](const Scene& s) { return s.animation.frames; })
        .def_property_readonly("tracks", &tracksList)
        .def_property_readonly("positions",
                               [](const py::object& self) -> py::object {
                                   const auto& p = self.cast<const Scene&>().animation.positions;
                                   return p ? py::object(positionsArray(*p, self)) : py::object(py::none());
                               })
        .def_property_readonly("mode", [](const Scene& s) { return toString(s.preserve.mode); })
        .def_property_readonly("coefficients", [](const Scene& s) { return s.preserve.coefficients; })
        .def_property_readonly("tolerance", [](const Scene& s) { return s.preserve.tolerance; })
        .def(
            "centers_at",
            [](const Scene& s, int frame) {
                checkFrame(s, frame);
                return ballPoints(s.ballsAtFrame(frame), &Ball::center);
            },
            py::arg("frame"), "Every ball's centre at a frame (N, 3), from the tracks or the positions.");
}

} // namespace mv::python
