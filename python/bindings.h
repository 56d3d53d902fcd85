#pragma once
#include "scene/scene.h"

#include <pybind11/pybind11.h>

namespace mv::python {

// Each part of the module, one file each.
void bindScene(pybind11::module_& m);
void bindVolume(pybind11::module_& m);
void bindGraph(pybind11::module_& m);
void bindMesh(pybind11::module_& m);
void bindAnimate(pybind11::module_& m);
// MetaVol's exceptions as Python's: bad input is ValueError, as the command line's exit code 2.
void translateErrors();

// ValueError unless 0 <= frame < the scene's frames.
void checkFrame(const Scene& scene, int frame);

} // namespace mv::python
