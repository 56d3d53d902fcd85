#include "ui/window/lecture_mode.h"

#include "preserve/moving_balls.h"

#include "ui/panels/matrices_panel.h"
#include "ui/view/layer.h"
#include "ui/view/scene_view.h"
#include "ui/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMenu>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>

#include <algorithm>
#include <array>

namespace mv::ui {

namespace {

struct LectureStep {
    const char* caption;
    std::array<bool, kLayerCount> layers; // centres, influence, edges, octree, outside, cube, legend, surface
    const char* panel;                    // the dock brought to the front
};

constexpr std::array<LectureStep, LectureMode::kSteps> kStepTable{{
    {"Step 1 (Sect. 2): move the balls along their paths",
     {true, true, false, false, false, true, true, false},
     "balls"},
    {"Step 2 (Sect. 4.1): classify the balls into sets: components of the metaball graph",
     {true, false, true, false, false, true, true, false},
     "components"},
    {"Step 3 (Appendix): take the union with the previous frame's partition",
     {true, false, true, false, false, true, true, false},
     "components"},
    {"Step 4 (Sect. 4.2): assign the weights w = d / sum d, d from G = sum c_s A^s",
     {true, false, true, false, false, true, true, false},
     "matrices"},
    {"Step 5 (Sect. 2 Step 4): search for mu per set: R, q <- (1 + w mu) R, q",
     {true, true, false, false, false, true, true, false},
     "volume_plot"},
    {"Step 6 (Sect. 3, 5): extract the surface F = 0",
     {true, false, false, false, false, true, true, true},
     "volume_plot"},
}};

constexpr int kWeightsStep = 4;
constexpr double kLectureFontPoints = 14.0;
constexpr double kLectureCaptionScale = 1.9;
// The step's panel beside the view: the view keeps over 60 % of the window.
constexpr double kPanelShare = 0.28;

QString plural(size_t n)
{
    return n == 1 ? "" : "s";
}

} // namespace

LectureMode::LectureMode(MainWindow& window) : QObject(&window), window_(window)
{
}

void LectureMode::addActions(QMenu* menu)
{
    QAction* next = menu->addAction(
        "&Next step", this, [this] { window_.statusBar()->showMessage(window_.setLectureStep(step_ % kSteps + 1)); });
    next->setShortcut(QKeySequence(Qt::Key_F6));
    QAction* previous = menu->addAction("&Previous step", this, [this] {
        window_.statusBar()->showMessage(window_.setLectureStep(std::max(1, step_ - 1)));
    });
    previous->setShortcut(QKeySequence(int(Qt::SHIFT) | Qt::Key_F6));
    QAction* leave = menu->addAction("&Leave lecture mode", this, [this] { window_.setLectureStep(0); });
    leave->setShortcut(QKeySequence(Qt::Key_Escape));
}

QString LectureMode::setStep(int step)
{
    step = std::clamp(step, 0, kSteps);
    SceneView& view = window_.view();
    if (step > 0 && step_ == 0)
        layersBefore_ = view.layers();
    const bool leaving = step == 0 && step_ != 0;
    const bool entering = step > 0 && step_ == 0;
    step_ = step;
    if (leaving) {
        view.setCaption("");
        view.setFontScale(1.0);
        for (size_t i = 0; i < kLayerCount; ++i)
            window_.setLayer(Layer(i), layersBefore_.on[i]);
        QApplication::setFont(fontBefore_);
        leaveLayout();
        return {};
    }
    if (step == 0)
        return {};
    if (entering)
        enterLayout();
    const LectureStep& s = kStepTable[size_t(step - 1)];
    QFont font = QApplication::font();
    font.setPointSizeF(std::max(font.pointSizeF(), kLectureFontPoints));
    QApplication::setFont(font);
    view.setFontScale(kLectureCaptionScale);
    for (size_t i = 0; i < kLayerCount; ++i)
        window_.setLayer(Layer(i), s.layers[i]);
    showOnly(s.panel);
    if (step == kWeightsStep)
        if (auto* matrices = window_.findChild<MatricesPanel*>())
            matrices->tabs()->setCurrentIndex(matrices->tabs()->count() - 1);
    return QString::fromUtf8(s.caption);
}

void LectureMode::enterLayout()
{
    fontBefore_ = QApplication::font();
    layoutBefore_ = window_.saveState();
    for (QToolBar* bar : window_.findChildren<QToolBar*>())
        bar->hide();             // the step sets the layers
    window_.statusBar()->hide(); // the caption says what the step shows
}

void LectureMode::leaveLayout()
{
    window_.restoreState(layoutBefore_);
    window_.statusBar()->show();
}

void LectureMode::showOnly(const char* panel)
{
    QDockWidget* shown = window_.findChild<QDockWidget*>(panel);
    for (QDockWidget* dock : window_.findChildren<QDockWidget*>())
        if (dock != shown)
            dock->hide();
    if (!shown)
        return;
    shown->setFloating(false);
    window_.addDockWidget(Qt::RightDockWidgetArea, shown);
    shown->show();
    shown->raise();
    window_.resizeDocks({shown}, {int(kPanelShare * window_.width())}, Qt::Horizontal);
}

void LectureMode::decorate(SceneView& view, const Scene& scene, const FrameSnapshot& snapshot,
                           const FrameResult* result) const
{
    if (step_ == 0)
        return;
    QString caption = QString::fromUtf8(kStepTable[size_t(step_ - 1)].caption);
    if (step_ == 1 && snapshot.frame > 0) {
        const std::vector<char> moving = movingBalls(scene.ballsAtFrame(snapshot.frame - 1), snapshot.balls);
        caption += QString(": %1 moving").arg(std::count(moving.begin(), moving.end(), 1));
    }
    if (step_ == 3 && result) {
        // Colour by the union partition that preservation adjusts, not by this frame's sets.
        FrameSnapshot shown = snapshot;
        shown.sets.clear();
        for (const SetResult& set : result->sets)
            shown.sets.push_back(set.balls);
        shown.setOf = setIndex(shown.sets, shown.balls.size());
        caption += QString(": %1 set%2").arg(shown.sets.size()).arg(plural(shown.sets.size()));
        view.setSnapshot(scene, shown);
    }
    if (step_ == 5 && result) {
        // Two sets' mu at most: a third line would push the caption into the picture.
        QStringList mus;
        int solved = 0;
        for (size_t k = 0; k < result->sets.size(); ++k) {
            const SetResult& set = result->sets[k];
            if (set.solved && solved++ < 2)
                mus << QString("set %1: mu = %2 (%3 volumes)").arg(k + 1).arg(set.mu, 0, 'g', 4).arg(set.evaluations);
        }
        if (solved > 2)
            mus << QString("%1 more").arg(solved - 2);
        caption += mus.isEmpty() ? QString(" | no set needed a solve at this frame") : " | " + mus.join(", ");
    }
    if (!result && step_ >= 3 && step_ <= 5)
        caption += " (preservation off or still computing)";
    // The step's name on the first line, what it does on the second, its numbers on the third: each fits a
    // projected view.
    const int split = caption.indexOf(": ");
    if (split > 0)
        caption = caption.left(split + 1) + "\n" + caption.mid(split + 2);
    caption.replace(" | ", "\n");
    view.setCaption(caption.toStdString());
}

} // namespace mv::ui
