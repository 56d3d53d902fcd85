#pragma once
#include "scene/particle_positions.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace mv::python {

using DoubleArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

// obj as a C-ordered float64 array of `dims` dimensions whose trailing size is `last` (-1: any), without a copy
// when it already is one. ValueError "NAME: reason" for anything else.
DoubleArray doubleArray(const pybind11::handle& obj, const char* name, int dims, long last = -1);

// The shape as Python prints it, "(5, 3)".
std::string shapeText(const pybind11::array& a);

// The vector as a NumPy array of that shape, which takes the vector's memory over: no copy.
template <typename T>
pybind11::array_t<T> arrayOf(std::vector<T>&& values, std::vector<pybind11::ssize_t> shape)
{
    auto* owned = new std::vector<T>(std::move(values));
    pybind11::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return pybind11::array_t<T>(shape, owned->data(), free);
}

// A (frames, balls, 3) float32 or float64 C-ordered array as a scene's positions, read in place: the positions
// keep the array alive. Any other numeric array is converted to float64 once. ValueError for another shape.
std::shared_ptr<const ParticlePositions> positionsOf(const pybind11::handle& obj, const char* name);

// The positions as a read-only (frames, balls, 3) array over their memory, kept alive by `owner`.
pybind11::array positionsArray(const ParticlePositions& positions, const pybind11::handle& owner);

} // namespace mv::python
