#pragma once
#include "scene/scene.h"
#include "ui/view_parameters.h"

#include <QWidget>

#include <array>
#include <memory>
#include <string>

class QVTKOpenGLNativeWidget;
class vtkRenderWindow;

namespace mv::ui {

class SceneView;

// The same frame's octree under the three criteria, side by side with their cell counts: the weak test of
// Fig. 2 (range), natural interval arithmetic (Sect. 3.1) and the paper's tight ranges (Sect. 3.2).
class CriteriaView : public QWidget {
    Q_OBJECT
public:
    explicit CriteriaView(QWidget* parent = nullptr);
    ~CriteriaView() override;

    // balls: the frame's balls (as the main view shows them).
    void setFrame(const Scene& scene, int frame, const std::vector<Ball>& balls, const ViewParameters& parameters,
                  int depthLimit);
    // The captions, for tests: one per criterion, with its counts.
    const std::array<std::string, 3>& captions() const { return captions_; }

private:
    QVTKOpenGLNativeWidget* widget_;
    std::array<std::unique_ptr<SceneView>, 3> views_;
    std::array<std::string, 3> captions_;
};

// Fills the three views of a window with the criteria; shared by CriteriaView and `metavol render --criteria`.
std::array<std::string, 3> fillCriteriaViews(std::array<std::unique_ptr<SceneView>, 3>& views, const Scene& scene,
                                             int frame, const std::vector<Ball>& balls,
                                             const ViewParameters& parameters, int depthLimit, bool resetCameras);

} // namespace mv::ui
