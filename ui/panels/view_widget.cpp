#include "ui/panels/view_widget.h"

#include "ui/panels/timeline.h"
#include "ui/view/ball_dragger.h"
#include "ui/view/scene_view.h"

#include <QMouseEvent>
#include <QTimer>
#include <QVBoxLayout>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <cmath>

namespace mv::ui {

namespace {
// A press and release closer than this (in pixels) is a click, not the end of a rotation.
constexpr int kClickSlop = 4;
} // namespace

ViewWidget::ViewWidget(SceneView& view, QWidget* parent)
    : QWidget(parent), view_(view), vtk_(new QVTKOpenGLNativeWidget(this)), timeline_(new Timeline(this))
{
    setObjectName("view");
    vtk_->setObjectName("viewVtk");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    layout->addWidget(vtk_, 1);
    layout->addWidget(timeline_);
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtk_->setRenderWindow(window);
    renderWindow_ = window;
    // Multisampling costs more than the whole frame's computation on a software renderer (llvmpipe).
    renderWindow_->SetMultiSamples(0);
    renderWindow_->AddRenderer(view_.renderer());
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    renderWindow_->GetInteractor()->SetInteractorStyle(style);
    vtk_->installEventFilter(this);

    dragger_ = std::make_unique<BallDragger>(renderWindow_->GetInteractor(), view_.renderer());
    dragger_->onMove = [this](const Vec3& p) {
        dragging_ = true;
        emit handleMoved(p);
    };
    dragger_->onEnd = [this] {
        if (!dragging_)
            return;
        dragging_ = false;
        emit handleReleased();
    };
}

ViewWidget::~ViewWidget()
{
    dragger_.reset();
}

void ViewWidget::redraw()
{
    if (renderPending_)
        return;
    renderPending_ = true;
    QTimer::singleShot(0, this, [this] {
        renderPending_ = false;
        view_.render();
    });
}

void ViewWidget::render()
{
    view_.render();
}

void ViewWidget::attachHandle(const Vec3& centre, double size)
{
    dragger_->attach(centre, size);
}

void ViewWidget::detachHandle()
{
    dragger_->detach();
}

double ViewWidget::handleRadius() const
{
    return dragger_->radius();
}

void ViewWidget::placeHandle(const Vec3& centre)
{
    dragger_->place(centre);
}

void ViewWidget::pick(const QPoint& at, bool cellPick)
{
    // VTK counts device pixels from the bottom; Qt counts logical pixels from the top.
    const double ratio = vtk_->devicePixelRatioF();
    const int px = int(std::lround(at.x() * ratio));
    const int py = int(std::lround((vtk_->height() - 1 - at.y()) * ratio));
    const bool octreeShown = view_.layers().octree();
    if (cellPick && octreeShown) {
        emit cellPicked(view_.pickCell(px, py));
        return;
    }
    const int ball = view_.pickBall(px, py);
    if (ball >= 0 || !octreeShown)
        emit ballPicked(ball);
    else
        emit cellPicked(view_.pickCell(px, py));
}

bool ViewWidget::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == vtk_ && (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseButtonRelease)) {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton && event->type() == QEvent::MouseButtonPress)
            pressPos_ = e->pos();
        else if (e->button() == Qt::LeftButton && (e->pos() - pressPos_).manhattanLength() < kClickSlop && !dragging_)
            pick(e->pos(), e->modifiers() & Qt::ControlModifier);
    }
    return QWidget::eventFilter(watched, event);
}

} // namespace mv::ui
