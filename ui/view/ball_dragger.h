#pragma once
#include "scene/scene.h"

#include <functional>
#include <memory>

class vtkRenderWindowInteractor;
class vtkRenderer;

namespace mv::ui {

// A VTK handle on the selected ball's centre: dragging it moves the ball in the view plane.
class BallDragger {
public:
    BallDragger(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer);
    ~BallDragger();
    BallDragger(const BallDragger&) = delete;
    BallDragger& operator=(const BallDragger&) = delete;

    // Shows the handle at the centre; size is the handle's radius in scene units, made larger where it would be
    // less than 18 px across on screen (at every render: the camera may have moved).
    void attach(const Vec3& centre, double size);
    void detach();
    // Follows an edit made elsewhere (the table, undo) without reporting a move.
    void place(const Vec3& centre);
    double radius() const;

    std::function<void(const Vec3&)> onMove; // during the drag, at each mouse move
    std::function<void()> onEnd;             // the drag finished (one undo step)

private:
    struct Internals;
    std::unique_ptr<Internals> d_;
};

} // namespace mv::ui
