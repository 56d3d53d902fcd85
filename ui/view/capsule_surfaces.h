#pragma once
#include "scene/scene.h"
#include "ui/view/vtk_building.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkActor;
class vtkPolyData;

namespace mv::ui {

// The influence regions of capsules, drawn as capsules: for each, a vtkCapsuleSource (a cylinder of length
// 2 |a| between half spheres of radius R) turned onto a and moved to the centre, all in one
// polydata coloured per capsule. Point balls are not in it (BallActors draws their spheres as glyphs), nor
// negative capsules (elementSurfaces draws every negative element apart).
vtkSmartPointer<vtkPolyData> capsuleSurfaces(const std::vector<Ball>& balls, const std::vector<Rgb>& colours,
                                             int resolution);

} // namespace mv::ui
