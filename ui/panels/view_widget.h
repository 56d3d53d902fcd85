#pragma once
#include "scene/scene.h"

#include <QWidget>

#include <memory>

class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;

namespace mv::ui {

class BallDragger;
class SceneView;
class Timeline;

// The 3D view as a widget: the VTK render window that shows a SceneView with the timeline under it, the
// handle that drags the selected ball, and clicks turned into picks. The timeline belongs to the view, not to
// a dock or a toolbar that a saved layout could hide or push off the screen. It knows nothing of the scene's
// edits; it reports what the mouse did.
class ViewWidget : public QWidget {
    Q_OBJECT
public:
    ViewWidget(SceneView& view, QWidget* parent = nullptr);
    ~ViewWidget() override;

    // Renders once on the next event-loop turn, however many changes came in during this one.
    void redraw();
    // Renders now (a screenshot needs the picture at once).
    void render();
    vtkGenericOpenGLRenderWindow* renderWindow() const { return renderWindow_; }
    Timeline* timeline() const { return timeline_; }

    // The drag handle on the selected ball's centre; size is its radius in scene units, made larger where it
    // would be less than 18 px across on screen.
    void attachHandle(const Vec3& centre, double size);
    void detachHandle();
    // Follows an edit made elsewhere (the table, undo) without reporting a move.
    void placeHandle(const Vec3& centre);
    // The handle's radius in scene units, as shown (tests).
    double handleRadius() const;

signals:
    // A click (not the end of a rotation) picked this ball or octree cell; -1 for empty space.
    void ballPicked(int ball);
    void cellPicked(int cell);
    // The handle moved to centre during a drag; the drag ended (one undo step).
    void handleMoved(const mv::Vec3& centre);
    void handleReleased();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void pick(const QPoint& at, bool cellPick);

    SceneView& view_;
    QVTKOpenGLNativeWidget* vtk_;
    Timeline* timeline_;
    vtkGenericOpenGLRenderWindow* renderWindow_;
    std::unique_ptr<BallDragger> dragger_;
    QPoint pressPos_;
    bool dragging_ = false;
    bool renderPending_ = false;
};

} // namespace mv::ui
