#pragma once
#include "scene/scene.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/criteria_scenes.h"
#include "ui/view/section_plane.h"

#include <QPointer>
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

    // balls: the frame's balls (as the main view shows them); section: the main view's, the same in all three.
    void setFrame(const Scene& scene, int frame, const std::vector<Ball>& balls, const ViewParameters& parameters,
                  int depthLimit, const SectionPlane& section = {});
    // The captions, for tests: one per criterion, with its counts.
    const std::array<std::string, 3>& captions() const { return captions_; }
    // Each view's counts per level (levelTable) and section, as drawn.
    const std::array<std::string, 3>& levelTables() const { return tables_; }
    std::array<SectionPlane, 3> sections() const;

private:
    QVTKOpenGLNativeWidget* widget_;
    std::array<std::unique_ptr<SceneView>, 3> views_;
    std::array<std::string, 3> captions_;
    std::array<std::string, 3> tables_;
};

// The criteria as a window of their own over parent: created on first use, raised after; `window` turns null
// when the user closes it.
CriteriaView* raiseCriteriaWindow(QWidget* parent, QPointer<CriteriaView>& window);

} // namespace mv::ui
