#pragma once
#include "scene/scene.h"
#include "ui/view/palette.h"

#include <vtkSmartPointer.h>

class vtkActor;
class vtkPolyData;
class vtkRenderer;
class vtkUnsignedCharArray;

// Small VTK building blocks the view's layers share.
namespace mv::ui {

// An actor with a polydata mapper, drawing data (may be null: set later).
vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data = nullptr);
void setColour(vtkActor* actor, const Rgb& colour);
// The actor's mapper draws data, in its own colour.
void setPolyInput(vtkActor* actor, vtkPolyData* data);
// The actor's mapper draws data with the RGB colours of its point array "colour".
void setPolyInputColoured(vtkActor* actor, vtkPolyData* data);
// An RGB array of unsigned chars, filled by pushColour.
vtkSmartPointer<vtkUnsignedCharArray> colourArray(const char* name);
void pushColour(vtkUnsignedCharArray* array, const Rgb& colour);
// The world length one pixel of the renderer spans at a point (its depth), for sizes kept in pixels.
double worldPerPixel(vtkRenderer* renderer, const Vec3& at);

} // namespace mv::ui
