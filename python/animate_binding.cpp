// metavol.animate: a preserved animation (paper Sect. 2 Steps 2 to 4, Sect. 4), as metavol animate.
#include "arrays.h"
#include "bindings.h"
#include "long_call.h"

#include "enum_names.h"
#include "preserve/animation.h"
#include "preserve/volume_drift.h"

#include <pybind11/stl.h>

#include <cmath>

namespace py = pybind11;

namespace mv::python {

namespace {

// What the worker keeps of each frame: O(frames x balls) numbers, never the frames' ball structs.
struct Collected {
    size_t balls = 0;
    std::vector<double> radii, densities, volumes, targets;
    std::vector<Partition> sets;
    std::vector<std::vector<double>> setVolumes, setTargets;
    long evaluations = 0, unreached = 0;

    void add(const FrameResult& f, PreserveMode mode)
    {
        for (const BallResult& b : f.balls) {
            radii.push_back(b.ball.radius);
            densities.push_back(b.ball.density);
        }
        volumes.push_back(f.totalVolume);
        targets.push_back(f.totalTarget);
        Partition& p = sets.emplace_back();
        auto& v = setVolumes.emplace_back();
        auto& t = setTargets.emplace_back();
        for (const SetResult& s : f.sets) {
            p.push_back(s.balls);
            v.push_back(s.volume);
            t.push_back(s.target);
            unreached += mode != PreserveMode::None && !s.reached;
        }
        if (f.frame > 0)
            evaluations += f.evaluations;
    }
};

struct Run {
    py::array_t<double> radii, densities;  // (frames, N), after each frame's adjustment
    py::array_t<double> volumes, targets;  // (frames,): the sets' total reached volume and target
    py::list sets, setVolumes, setTargets; // per frame: one entry per set of the frame's union partition
    std::string mode;
    double tolerance = 0, leafEdge = 0, latticeRelError = 0, trueVolumeBound = 0, seconds = 0;
    long evaluations = 0, unreached = 0;

    // As metavol animate --json's drift_last and drift_max: the total against frame 0.
    double driftLast() const
    {
        const auto v = volumes.unchecked<1>();
        return v.shape(0) ? relativeDrift(v(0), v(v.shape(0) - 1)) : 0.0;
    }
    double driftMax() const
    {
        const auto v = volumes.unchecked<1>();
        double worst = 0;
        for (py::ssize_t k = 0; k < v.shape(0); ++k)
            worst = std::max(worst, std::fabs(relativeDrift(v(0), v(k))));
        return worst;
    }
};

template <typename E>
E option(const std::string& text, const char* name)
{
    if (const auto v = fromString<E>(text))
        return *v;
    throw py::value_error(std::string(name) + ": must be " + enumList<E>() + ", got \"" + text + "\"");
}

// The settings of metavol animate: the scene's preserve block, then what the call gives.
struct AnimateArguments {
    std::optional<std::string> mode;
    std::optional<double> tolerance;
    std::optional<std::vector<double>> coefficients;
    std::string weights, control, solver, target;
    int frames = 0;
    double eps = 0, latticeRelError = 0;
};

PreserveOptions optionsFrom(const AnimateArguments& a, const Scene& scene)
{
    PreserveOptions p = preserveOptionsOf(scene);
    if (a.mode)
        p.mode = option<PreserveMode>(*a.mode, "mode");
    if (a.coefficients)
        p.coefficients = *a.coefficients;
    if (a.tolerance)
        p.solver.tolerance = *a.tolerance;
    p.localWeights = option<WeightScheme>(a.weights, "weights");
    if (p.localWeights == WeightScheme::Equal)
        throw py::value_error("weights: must be walks or hops, got \"equal\" (global mode weighs equally)");
    p.solver.control = option<Control>(a.control, "control");
    p.solver.method = option<SolverMethod>(a.solver, "solver");
    p.target = option<TargetRule>(a.target, "target");
    if (a.frames < 0)
        throw py::value_error("frames: must be >= 1, got " + std::to_string(a.frames));
    p.frames = a.frames;
    if (a.eps < 0 || a.latticeRelError < 0)
        throw py::value_error(a.eps < 0 ? "eps: must be > 0" : "lattice_rel_error: must be > 0");
    p.eps = a.eps;
    if (a.latticeRelError > 0)
        p.latticeRelError = a.latticeRelError;
    return p;
}

template <typename T>
py::list listOfArrays(const std::vector<std::vector<T>>& lists)
{
    py::list out;
    for (const auto& l : lists)
        out.append(arrayOf(std::vector<T>(l), {py::ssize_t(l.size())}));
    return out;
}

py::list framesOfSets(const std::vector<Partition>& frames)
{
    py::list out;
    for (const Partition& p : frames) {
        std::vector<std::vector<int64_t>> sets;
        for (const auto& s : p)
            sets.emplace_back(s.begin(), s.end());
        out.append(listOfArrays(sets));
    }
    return out;
}

Run animate(const Scene& given, const py::handle& positions, const AnimateArguments& a, const CallControl& control)
{
    Scene scene = given;
    if (!positions.is_none())
        usePositions(scene, positionsOf(positions, "positions"), "positions");
    PreserveOptions options = optionsFrom(a, scene);
    WorkMeter meter = callMeter(control);
    options.meter = &meter;
    Collected c;
    c.balls = scene.balls.size();
    Run run;
    runLongCall(meter, control, [&] {
        PreservingAnimation animation(scene, options);
        while (!animation.finished()) {
            const FrameResult f = animation.next();
            c.add(f, options.mode);
            // The frames left cost about what the frames so far did, as for the command line's progress.
            meter.setExpected(double(meter.terms()) * animation.frames() / (f.frame + 1));
            meter.throwIfStopped();
        }
        run.leafEdge = animation.leafEdge();
        run.latticeRelError = animation.latticeError();
        run.trueVolumeBound = animation.trueVolumeBound();
    });
    const auto frames = py::ssize_t(c.volumes.size()), n = py::ssize_t(c.balls);
    run.radii = arrayOf(std::move(c.radii), {frames, n});
    run.densities = arrayOf(std::move(c.densities), {frames, n});
    run.volumes = arrayOf(std::move(c.volumes), {frames});
    run.targets = arrayOf(std::move(c.targets), {frames});
    run.sets = framesOfSets(c.sets);
    run.setVolumes = listOfArrays(c.setVolumes);
    run.setTargets = listOfArrays(c.setTargets);
    run.mode = toString(options.mode);
    run.tolerance = options.solver.tolerance;
    run.evaluations = c.evaluations;
    run.unreached = c.unreached;
    return run;
}

} // namespace

void bindAnimate(py::module_& m)
{
    py::class_<Run>(m, "Run", "A preserved animation's frames, as metavol animate reports them.")
        .def_readonly("radii", &Run::radii, "(frames, N): R after each frame's adjustment")
        .def_readonly("densities", &Run::densities, "(frames, N): q after each frame's adjustment")
        .def_readonly("volumes", &Run::volumes, "(frames,): the total volume each frame reached")
        .def_readonly("targets", &Run::targets, "(frames,): the total volume each frame had to keep")
        .def_readonly("sets", &Run::sets, "per frame, the sets (int64 arrays of ball indices) of its union partition")
        .def_readonly("set_volumes", &Run::setVolumes, "per frame, each set's reached volume")
        .def_readonly("set_targets", &Run::setTargets, "per frame, each set's target")
        .def_readonly("mode", &Run::mode)
        .def_readonly("tolerance", &Run::tolerance)
        .def_readonly("leaf_edge", &Run::leafEdge)
        .def_readonly("lattice_rel_error", &Run::latticeRelError)
        .def_readonly("true_volume_bound", &Run::trueVolumeBound, "NaN when eps was given")
        .def_readonly("evaluations", &Run::evaluations, "volume measurements after frame 0")
        .def_readonly("unreached", &Run::unreached, "set-frames that ended more than tolerance / 2 from their target")
        .def_property_readonly("drift_last", &Run::driftLast)
        .def_property_readonly("drift_max", &Run::driftMax)
        .def_property_readonly("frames", [](const Run& r) { return r.volumes.shape(0); })
        .def("__repr__", [](const Run& r) {
            return "<metavol.Run " + std::to_string(r.volumes.shape(0)) + " frames, mode " + r.mode + ", drift_max " +
                   std::to_string(r.driftMax()) + ">";
        });
    m.def(
        "animate",
        [](const Scene& scene, const py::object& positions, std::optional<std::string> mode,
           std::optional<double> tolerance, std::optional<std::vector<double>> coefficients, std::string weights,
           std::string control, std::string solver, std::string target, int frames, double eps, double latticeRelError,
           double termBudget, int threads, py::object progress) {
            const AnimateArguments a{std::move(mode),
                                     tolerance,
                                     std::move(coefficients),
                                     std::move(weights),
                                     std::move(control),
                                     std::move(solver),
                                     std::move(target),
                                     frames,
                                     eps,
                                     latticeRelError};
            return animate(scene, positions, a, CallControl{std::move(progress), threads, termBudget});
        },
        py::arg("scene"), py::arg("positions") = py::none(), py::arg("mode") = py::none(),
        py::arg("tolerance") = py::none(), py::arg("coefficients") = py::none(),
        py::arg("weights") = toString(PreserveOptions{}.localWeights),
        py::arg("control") = toString(SolverOptions{}.control), py::arg("solver") = toString(SolverOptions{}.method),
        py::arg("target") = toString(PreserveOptions{}.target), py::arg("frames") = 0, py::arg("eps") = 0.0,
        py::arg("lattice_rel_error") = 0.0, py::arg("term_budget") = double(kDefaultTermBudget), py::arg("threads") = 0,
        py::arg("progress") = py::none(),
        "Runs the scene's animation, or with positions (frames, N, 3) every ball's centres from them, with volume "
        "preservation; mode, tolerance and coefficients default to the scene's preserve block, as for metavol "
        "animate.");
}

} // namespace mv::python
