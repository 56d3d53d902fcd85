// Scene.volume: the volume of {F > 0} with error control, as metavol volume --rel-error.
#include "bindings.h"
#include "long_call.h"

#include "field/field.h"
#include "field/kernel.h"
#include "volume/error_control.h"

#include <pybind11/stl.h>

namespace py = pybind11;

namespace mv::python {

namespace {

// What metavol volume --json reports under --rel-error, under the same names.
struct Volume {
    double volume = 0, lower = 0, upper = 0;
    double estimatedError = 0; // absolute (certified: half the bounds' width)
    double relErrorTarget = 0;
    int depth = 0;
    double leafEdge = 0;
    bool converged = false, certified = false;
    int passes = 0;
    std::string stopReason;
    double cellsLower = 0, cellsUpper = 0;
    uint64_t inside = 0, undetermined = 0, visited = 0, evaluations = 0, ballTerms = 0;
    double seconds = 0;
};

template <typename E>
E option(const std::string& text, const char* name)
{
    if (const auto v = fromString<E>(text))
        return *v;
    throw py::value_error(std::string(name) + ": must be " + enumList<E>() + ", got \"" + text + "\"");
}

Volume report(const ControlledVolume& c, double relError)
{
    Volume v;
    v.volume = c.estimate.volume;
    v.lower = c.estimate.lower;
    v.upper = c.estimate.upper;
    v.estimatedError = c.estimate.estimatedError;
    v.relErrorTarget = relError;
    v.depth = c.result.depth;
    v.leafEdge = c.result.leafEdge;
    v.converged = c.converged;
    v.certified = c.certified;
    v.passes = c.passes;
    v.stopReason = c.stopReason;
    v.cellsLower = c.result.cellsLower;
    v.cellsUpper = c.result.cellsUpper;
    v.inside = c.result.cells.inside;
    v.undetermined = c.result.cells.undetermined;
    v.visited = c.result.cells.visited;
    v.evaluations = c.result.evaluations;
    v.ballTerms = c.result.ballTerms;
    v.seconds = c.result.seconds;
    return v;
}

Volume volumeOf(const Scene& scene, double relError, bool certified, int frame, const std::string& criterion,
                const std::string& leaf, uint64_t cellBudget, const CallControl& control)
{
    checkFrame(scene, frame);
    if (!(relError > 0))
        throw py::value_error("rel_error: must be > 0, got " + std::to_string(relError));
    SubdivisionOptions s;
    s.criterion = option<Criterion>(criterion, "criterion");
    s.leaf = option<LeafRule>(leaf, "leaf");
    s.cellBudget = cellBudget;
    ErrorControlOptions e;
    e.relError = relError;
    e.certified = certified;
    WorkMeter meter = callMeter(control);
    s.meter = &meter;
    ControlledVolume result;
    const Field field(scene.ballsAtFrame(frame), kernelByName(scene.kernel), scene.threshold);
    runLongCall(meter, control, [&] { result = refineToRelativeError(field, s, e); });
    return report(result, relError);
}

} // namespace

void bindVolume(py::module_& m)
{
    py::class_<Volume>(m, "Volume", "A volume with its certified bounds, as metavol volume --json reports it.")
        .def_readonly("volume", &Volume::volume)
        .def_readonly("lower", &Volume::lower, "certified: the true volume is at least this")
        .def_readonly("upper", &Volume::upper, "certified: the true volume is at most this")
        .def_readonly("estimated_error", &Volume::estimatedError, "absolute")
        .def_readonly("rel_error_target", &Volume::relErrorTarget)
        .def_readonly("depth", &Volume::depth)
        .def_readonly("leaf_edge", &Volume::leafEdge)
        .def_readonly("converged", &Volume::converged)
        .def_readonly("certified", &Volume::certified)
        .def_readonly("passes", &Volume::passes)
        .def_readonly("stop_reason", &Volume::stopReason)
        .def_readonly("cells_lower", &Volume::cellsLower)
        .def_readonly("cells_upper", &Volume::cellsUpper)
        .def_readonly("cells_inside", &Volume::inside)
        .def_readonly("cells_undetermined", &Volume::undetermined)
        .def_readonly("cells_visited", &Volume::visited)
        .def_readonly("evaluations", &Volume::evaluations)
        .def_readonly("ball_terms", &Volume::ballTerms)
        .def_readonly("seconds", &Volume::seconds)
        .def("__float__", [](const Volume& v) { return v.volume; })
        .def("__repr__", [](const Volume& v) {
            return "<metavol.Volume " + std::to_string(v.volume) + " in [" + std::to_string(v.lower) + ", " +
                   std::to_string(v.upper) + "], depth " + std::to_string(v.depth) +
                   (v.converged ? "" : ", not converged") + ">";
        });
    py::class_<Scene> scene = py::reinterpret_borrow<py::class_<Scene>>(m.attr("Scene"));
    scene.def(
        "volume",
        [](const Scene& s, double relError, bool certified, int frame, const std::string& criterion,
           const std::string& leaf, uint64_t cellBudget, double termBudget, int threads, py::object progress) {
            return volumeOf(s, relError, certified, frame, criterion, leaf, cellBudget,
                            CallControl{std::move(progress), threads, termBudget});
        },
        py::arg("rel_error") = 1e-4, py::arg("certified") = false, py::arg("frame") = 0,
        py::arg("criterion") = toString(Criterion::Tight), py::arg("leaf") = toString(LeafRule::Quadratic),
        py::arg("cell_budget") = kDefaultCellBudget, py::arg("term_budget") = double(kDefaultTermBudget),
        py::arg("threads") = 0, py::arg("progress") = py::none(),
        "The volume of {F > 0} at a frame, refined until the estimated relative error is at most rel_error (with "
        "certified, until the certified bounds are); as metavol volume --rel-error.");
}

} // namespace mv::python
