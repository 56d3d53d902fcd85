#pragma once
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/layer.h"

#include <vtkSmartPointer.h>

class vtkActor;
class vtkRenderer;
class vtkSphereSource;

namespace mv::ui {

// The balls' layers: centres and influence spheres coloured by set (instanced glyphs), the influence regions
// of capsules, planes, ellipsoids and cubes as their surfaces (one actor, built only when the frame has such
// elements), negative elements' regions as a wireframe of their own colour, and the metaball graph's edges.
class BallActors {
public:
    explicit BallActors(vtkRenderer* renderer);

    void build(const FrameSnapshot& snapshot);
    void show(const LayerSet& layers, bool influenceWireframe);
    // The centres' radius in scene units: a fraction of the smallest ball, so that none hides another.
    double centreRadius() const { return centreRadius_; }

private:
    vtkSmartPointer<vtkSphereSource> centreSphere_;
    vtkSmartPointer<vtkSphereSource> unitSphere_;
    vtkSmartPointer<vtkActor> centres_;
    vtkSmartPointer<vtkActor> influence_;
    vtkSmartPointer<vtkActor> shapes_;
    vtkSmartPointer<vtkActor> negatives_;
    vtkSmartPointer<vtkActor> edges_;
    bool hasShapes_ = false;
    bool hasNegatives_ = false;
    double centreRadius_ = 0.1;
};

} // namespace mv::ui
