#include "ui/view/ball_dragger.h"

#include "ui/view/vtk_building.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkHandleWidget.h>
#include <vtkNew.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereHandleRepresentation.h>

#include <algorithm>

namespace mv::ui {

struct BallDragger::Internals {
    vtkNew<vtkHandleWidget> widget;
    vtkNew<vtkSphereHandleRepresentation> handle;
    vtkNew<vtkCallbackCommand> moved;
    vtkNew<vtkCallbackCommand> ended;
    vtkNew<vtkCallbackCommand> rendering;
    vtkRenderer* renderer = nullptr;
    double size = 0; // the radius asked for, in scene units
    bool placing = false;

    // At least kHandlePixels across on screen however far the camera is, so that a mouse can take it.
    void fitToScreen()
    {
        constexpr double kHandlePixels = 18.0;
        if (!widget->GetEnabled())
            return;
        double p[3];
        handle->GetWorldPosition(p);
        const double r = std::max(size, 0.5 * kHandlePixels * worldPerPixel(renderer, Vec3(p[0], p[1], p[2])));
        if (r != handle->GetSphereRadius())
            handle->SetSphereRadius(r);
    }
};

BallDragger::BallDragger(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer)
    : d_(std::make_unique<Internals>())
{
    d_->handle->GetProperty()->SetColor(1.0, 0.85, 0.0);
    d_->handle->GetProperty()->SetOpacity(0.7);
    d_->handle->GetSelectedProperty()->SetColor(1.0, 0.5, 0.0);
    d_->widget->SetInteractor(interactor);
    d_->widget->SetCurrentRenderer(renderer);
    d_->widget->SetRepresentation(d_->handle);
    d_->widget->EnableAxisConstraintOff();
    d_->moved->SetClientData(this);
    d_->moved->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
        auto* me = static_cast<BallDragger*>(self);
        if (me->d_->placing || !me->onMove)
            return;
        double p[3];
        me->d_->handle->GetWorldPosition(p);
        me->onMove(Vec3(p[0], p[1], p[2]));
    });
    d_->ended->SetClientData(this);
    d_->ended->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
        auto* me = static_cast<BallDragger*>(self);
        if (me->onEnd)
            me->onEnd();
    });
    d_->renderer = renderer;
    d_->rendering->SetClientData(d_.get());
    d_->rendering->SetCallback(
        [](vtkObject*, unsigned long, void* d, void*) { static_cast<Internals*>(d)->fitToScreen(); });
    renderer->AddObserver(vtkCommand::StartEvent, d_->rendering);
    d_->widget->AddObserver(vtkCommand::InteractionEvent, d_->moved);
    d_->widget->AddObserver(vtkCommand::EndInteractionEvent, d_->ended);
}

BallDragger::~BallDragger()
{
    d_->widget->EnabledOff();
    d_->widget->RemoveAllObservers();
    d_->renderer->RemoveObserver(d_->rendering);
}

void BallDragger::attach(const Vec3& centre, double size)
{
    d_->handle->SetHandleSize(8);
    d_->size = size;
    d_->handle->SetSphereRadius(size);
    place(centre);
    d_->widget->EnabledOn();
    d_->fitToScreen();
}

double BallDragger::radius() const
{
    return d_->handle->GetSphereRadius();
}

void BallDragger::detach()
{
    d_->widget->EnabledOff();
}

void BallDragger::place(const Vec3& centre)
{
    d_->placing = true;
    double p[3] = {centre.x(), centre.y(), centre.z()};
    d_->handle->SetWorldPosition(p);
    d_->placing = false;
}

} // namespace mv::ui
