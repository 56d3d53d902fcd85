#pragma once
#include "preserve/animation.h"
#include "scene/scene.h"
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/layer.h"

#include <QByteArray>
#include <QFont>
#include <QObject>
#include <QString>

class QMenu;

namespace mv::ui {

class MainWindow;
class SceneView;

// Lecture mode: one frame walked through as the paper's Sect. 2 does, each step shown in the view with a
// caption naming it, in projector-sized type. Made for a projector (1280 x 720 or 1920 x 1080): the 3D view
// takes most of the window, one panel sits beside it (the one the step is about), the timeline stays under
// the view; the toolbar, the status bar and the other panels come back on leaving. Step 0 is off; steps
// 1..kSteps are the paper's.
class LectureMode : public QObject {
    Q_OBJECT
public:
    static constexpr int kSteps = 6;

    explicit LectureMode(MainWindow& window);

    // Lecture > Next step (F6), Previous step (Shift+F6), Leave (Esc).
    void addActions(QMenu* menu);
    // Sets the step's layers, type size and panel and returns its caption; leaving (0) restores the layers
    // shown before. The window recomputes the frame afterwards.
    QString setStep(int step);
    int step() const { return step_; }
    // What the current step changes in the frame's picture: the caption with the step's numbers, and at
    // step 3 the sets coloured by the union partition that preservation adjusts.
    void decorate(SceneView& view, const Scene& scene, const FrameSnapshot& snapshot, const FrameResult* result) const;

private:
    void enterLayout();
    void leaveLayout();
    void showOnly(const char* panel);

    MainWindow& window_;
    int step_ = 0;
    LayerSet layersBefore_;
    QByteArray layoutBefore_; // the docks and toolbars as they stood, restored on leaving
    QFont fontBefore_;        // the application's font as it stood: QFont() is not the platform's font
};

} // namespace mv::ui
