#include "ui/panels/criteria_view.h"

#include "ui/frame/compute_snapshot.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/layer.h"
#include "ui/view/scene_view.h"

#include <QVBoxLayout>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

namespace mv::ui {

CriteriaView::CriteriaView(QWidget* parent) : QWidget(parent), widget_(new QVTKOpenGLNativeWidget(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(widget_);
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    window->SetMultiSamples(0);
    widget_->setRenderWindow(window);
    for (auto& v : views_) {
        v = std::make_unique<SceneView>();
        window->AddRenderer(v->renderer());
        v->setFontScale(1.7); // a third of the width: the counts must stay readable
    }
    setWindowTitle("Criteria side by side - MetaVol");
    resize(1500, 560);
}

CriteriaView::~CriteriaView() = default;

std::array<SectionPlane, 3> CriteriaView::sections() const
{
    return {views_[0]->section(), views_[1]->section(), views_[2]->section()};
}

void CriteriaView::setFrame(const Scene& scene, int frame, const std::vector<Ball>& balls,
                            const ViewParameters& parameters, int depthLimit, const SectionPlane& section)
{
    const bool first = captions_[0].empty();
    const CriteriaText text = fillCriteriaViews(views_, scene, frame, balls, parameters, depthLimit, first, section);
    captions_ = text.captions;
    tables_ = text.levelTables;
    for (auto& v : views_)
        v->prepareRender();
    widget_->renderWindow()->Render();
}

CriteriaView* raiseCriteriaWindow(QWidget* parent, QPointer<CriteriaView>& window)
{
    if (!window) {
        window = new CriteriaView(parent);
        window->setWindowFlag(Qt::Window);
        window->setAttribute(Qt::WA_DeleteOnClose);
    }
    window->show();
    window->raise();
    return window;
}

} // namespace mv::ui
