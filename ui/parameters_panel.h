#pragma once
#include "scene/scene.h"
#include "ui/view_parameters.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace mv::ui {

// The scene's kernel and T0 (edits, undoable) and how the window subdivides (view settings). Changes
// apply at once.
class ParametersPanel : public QWidget {
    Q_OBJECT
public:
    explicit ParametersPanel(QWidget* parent = nullptr);

    void setScene(const Scene& scene);
    void setViewParameters(const ViewParameters& parameters);
    ViewParameters viewParameters() const;

    QComboBox* kernelBox() const { return kernel_; }
    QDoubleSpinBox* thresholdBox() const { return threshold_; }
    QSpinBox* depthBox() const { return depth_; }
    QComboBox* criterionBox() const { return criterion_; }

signals:
    void kernelEdited(const QString& kernel);
    void thresholdEdited(double threshold);
    void viewParametersChanged(const mv::ui::ViewParameters& parameters);

private:
    QComboBox* kernel_;
    QDoubleSpinBox* threshold_;
    QSpinBox* depth_;
    QDoubleSpinBox* relError_;
    QComboBox* criterion_;
    QComboBox* leaf_;
    ViewParameters parameters_;
    bool filling_ = false;
};

} // namespace mv::ui
