// Lecture mode: one frame walked through as the paper's Sect. 2 does, each step shown in the view and the
// panels with a caption naming it, in projector-sized type.
#include "ui/main_window.h"

#include "ui/balls_panel.h"
#include "ui/matrices_panel.h"
#include "ui/series_worker.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMenuBar>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>

namespace mv::ui {

namespace {

struct LectureStep {
    const char* caption;
    std::array<bool, kLayerCount> layers; // centres, influence, edges, octree, outside, cube, legend, surface
    const char* panel;                    // the dock brought to the front
};

constexpr std::array<LectureStep, MainWindow::kLectureSteps> kSteps{{
    {"Step 1 (Sect. 2): move the balls along their paths", {true, true, false, false, false, true, true, false},
     "balls"},
    {"Step 2 (Sect. 4.1): classify the balls into sets: components of the metaball graph",
     {true, false, true, false, false, true, true, false}, "components"},
    {"Step 3 (Appendix): take the union with the previous frame's partition",
     {true, false, true, false, false, true, true, false}, "components"},
    {"Step 4 (Sect. 4.2): assign the weights w = d / sum d, d from G = sum c_s A^s",
     {true, false, true, false, false, true, true, false}, "matrices"},
    {"Step 5 (Sect. 2 Step 4): search for mu per set: R, q <- (1 + w mu) R, q",
     {true, true, false, false, false, true, true, false}, "volume_plot"},
    {"Step 6 (Sect. 3, 5): extract the surface F = 0", {true, false, false, false, false, true, true, true},
     "volume_plot"},
}};

} // namespace

QString MainWindow::setLectureStep(int step)
{
    step = std::clamp(step, 0, kLectureSteps);
    if (step > 0 && lectureStep_ == 0)
        layersBeforeLecture_ = view_.layers();
    const bool leaving = step == 0 && lectureStep_ != 0;
    lectureStep_ = step;
    if (leaving) {
        view_.setCaption("");
        view_.setFontScale(1.0);
        for (size_t i = 0; i < kLayerCount; ++i)
            setLayer(Layer(i), layersBeforeLecture_.on[i]);
        QApplication::setFont(QFont());
        refresh();
        return {};
    }
    if (step == 0)
        return {};
    const LectureStep& s = kSteps[size_t(step - 1)];
    // Projector-sized type: the caption in the view and the panels' text.
    QFont font = QApplication::font();
    font.setPointSizeF(std::max(font.pointSizeF(), 14.0));
    QApplication::setFont(font);
    view_.setFontScale(1.6);
    for (size_t i = 0; i < kLayerCount; ++i)
        if (layerActions_[i]->isEnabled())
            setLayer(Layer(i), s.layers[i]);
    if (auto* dock = findChild<QDockWidget*>(s.panel))
        dock->raise();
    if (step == 4)
        if (auto* tabs = matrices_->tabs())
            tabs->setCurrentIndex(tabs->count() - 1); // the weights
    refresh();
    return QString::fromUtf8(s.caption);
}

// Called by refresh(): what the current step changes in the frame's picture.
void MainWindow::applyLecture()
{
    if (lectureStep_ == 0)
        return;
    QString caption = QString::fromUtf8(kSteps[size_t(lectureStep_ - 1)].caption);
    FrameSnapshot shown = snapshot_;
    if (lectureStep_ == 1 && frame_ > 0) {
        // The moving balls: the ones whose centre differs from the previous frame's.
        const std::vector<Ball> previous = scene_.ballsAtFrame(frame_ - 1);
        int moving = 0;
        for (size_t i = 0; i < shown.balls.size() && i < previous.size(); ++i)
            moving += shown.balls[i].center != previous[i].center;
        caption += QString(": %1 moving").arg(moving);
    }
    if (lectureStep_ == 3 && shownResult_) {
        // Colour by the union partition that preservation adjusts, not by this frame's components.
        shown.sets.clear();
        for (const SetResult& set : shownResult_->sets)
            shown.sets.push_back(set.balls);
        shown.setOf = blockIndex(shown.sets, shown.balls.size());
        caption += QString(": %1 set%2").arg(shown.sets.size()).arg(shown.sets.size() == 1 ? "" : "s");
    }
    if (lectureStep_ == 5 && shownResult_) {
        QString mus;
        int shown = 0;
        for (size_t k = 0; k < shownResult_->sets.size() && shown < 4; ++k) {
            const SetResult& set = shownResult_->sets[k];
            if (!set.solved)
                continue;
            mus += QString("%1set %2: mu = %3 (%4 volumes)")
                       .arg(shown++ ? ", " : " | ")
                       .arg(k + 1)
                       .arg(set.mu, 0, 'g', 4)
                       .arg(set.evaluations);
        }
        caption += mus.isEmpty() ? QString(" | no set needed a solve at this frame") : mus;
    }
    if (!shownResult_ && lectureStep_ >= 3 && lectureStep_ <= 5)
        caption += " (preservation off or still computing)";
    // The step's name on the first line, what it does on the second: both fit a projected view.
    const int split = caption.indexOf(": ");
    if (split > 0)
        caption = caption.left(split + 1) + "\n" + caption.mid(split + 2);
    view_.setCaption(caption.toStdString());
    if (lectureStep_ == 3)
        view_.setSnapshot(scene_, shown);
}

} // namespace mv::ui
