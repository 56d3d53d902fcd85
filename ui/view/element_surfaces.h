#pragma once
#include "scene/scene.h"
#include "ui/view/vtk_building.h"

#include <vtkSmartPointer.h>

#include <vector>

class vtkPolyData;

namespace mv::ui {

// Which of the influence layer's drawings shows a ball's region: point balls as instanced spheres, capsules
// as vtkCapsuleSource capsules, planes, ellipsoids and cubes as elementSurfaces, and every negative element,
// whatever its type, apart as a wireframe of its own colour, since it carves the liquid instead of making it.
enum class RegionDrawing { Sphere, Capsule, Element, Negative };
RegionDrawing regionDrawing(const Ball& ball);

// The influence regions {D < R} of the balls drawn as `which` (Element or Negative), in one polydata with
// normals and each ball's colour. Each is a sphere of radius R in the element's frame, every vertex v moved to
// v + sign(v_k) h_k along each local axis k: with the half sizes h, the boundary of a cube's box grown by R,
// a plane's rectangle (h_z = 0) or a capsule's segment (h = (|a|, 0, 0) along its axis); an ellipsoid's is
// the sphere scaled by size_k. Then turned by the rotation and moved to the centre.
vtkSmartPointer<vtkPolyData> elementSurfaces(const std::vector<Ball>& balls, const std::vector<Rgb>& colours,
                                             int resolution, RegionDrawing which);

// The same regions as lines: the images of the sphere's parallels and meridians (resolution meridians,
// resolution / 2 bands), which read as a globe where a triangle wireframe's diagonals across a cube's flat
// sides would not. The negative elements' drawing: a hole is outlined, not filled.
vtkSmartPointer<vtkPolyData> elementOutlines(const std::vector<Ball>& balls, int resolution, RegionDrawing which);

} // namespace mv::ui
