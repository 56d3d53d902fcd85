#include "arrays.h"

namespace py = pybind11;

namespace mv::python {

std::string shapeText(const py::array& a)
{
    std::string text = "(";
    for (py::ssize_t k = 0; k < a.ndim(); ++k)
        text += (k ? ", " : "") + std::to_string(a.shape(k));
    return text + (a.ndim() == 1 ? ",)" : ")");
}

namespace {

std::string wantedShape(int dims, long last)
{
    if (dims == 1)
        return "(N,)";
    if (dims == 2)
        return "(N, " + (last < 0 ? std::string("M") : std::to_string(last)) + ")";
    return "(frames, N, " + std::to_string(last) + ")";
}

void checkShape(const py::array& a, const char* name, int dims, long last)
{
    if (a.ndim() != dims || (last >= 0 && a.shape(dims - 1) != last))
        throw py::value_error(std::string(name) + ": must have shape " + wantedShape(dims, last) + ", got " +
                              shapeText(a));
}

py::array numericArray(const py::handle& obj, const char* name)
{
    py::array a = py::array::ensure(obj);
    if (!a)
        throw py::value_error(std::string(name) + ": must be an array of numbers");
    const char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
        throw py::value_error(std::string(name) + ": must be an array of numbers, not of dtype " +
                              std::string(py::str(a.dtype())));
    return a;
}

} // namespace

DoubleArray doubleArray(const py::handle& obj, const char* name, int dims, long last)
{
    py::array a = numericArray(obj, name);
    checkShape(a, name, dims, last);
    return DoubleArray::ensure(a);
}

std::shared_ptr<const ParticlePositions> positionsOf(const py::handle& obj, const char* name)
{
    py::array a = numericArray(obj, name);
    checkShape(a, name, 3, 3);
    using Precision = ParticlePositions::Precision;
    const bool single = a.dtype().is(py::dtype::of<float>());
    py::array data = single ? py::array(py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a))
                            : py::array(DoubleArray::ensure(a));
    // The engine reads the positions on worker threads without the GIL; the last reference goes with it held.
    auto* keep = new py::object(data);
    std::shared_ptr<const void> owner(keep, [](const void* p) {
        py::gil_scoped_acquire gil;
        delete static_cast<const py::object*>(p);
    });
    return std::make_shared<const ParticlePositions>(owner, data.data(),
                                                     single ? Precision::Float32 : Precision::Float64,
                                                     size_t(data.shape(0)), size_t(data.shape(1)));
}

py::array positionsArray(const ParticlePositions& p, const py::handle& owner)
{
    const bool single = p.precision() == ParticlePositions::Precision::Float32;
    const auto item = py::ssize_t(single ? sizeof(float) : sizeof(double));
    const std::vector<py::ssize_t> shape{py::ssize_t(p.frames()), py::ssize_t(p.balls()), 3};
    const std::vector<py::ssize_t> strides{shape[1] * 3 * item, 3 * item, item};
    py::array a(single ? py::dtype::of<float>() : py::dtype::of<double>(), shape, strides, p.data(), owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

} // namespace mv::python
