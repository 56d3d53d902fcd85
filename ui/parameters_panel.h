#pragma once
#include "scene/scene.h"
#include "ui/view_parameters.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace mv::ui {

// The scene's kernel, T0 and preserve block (edits, undoable), and how the window subdivides, preserves and
// meshes (view settings). Changes apply at once.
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
    QComboBox* modeBox() const { return mode_; }
    QLineEdit* coefficientsEdit() const { return coefficients_; }
    QComboBox* controlBox() const { return control_; }

signals:
    void kernelEdited(const QString& kernel);
    void thresholdEdited(double threshold);
    void preserveEdited(const mv::PreserveSettings& preserve);
    void viewParametersChanged(const mv::ui::ViewParameters& parameters);

private:
    void emitPreserve();

    QComboBox* kernel_;
    QDoubleSpinBox* threshold_;
    QSpinBox* depth_;
    QDoubleSpinBox* relError_;
    QComboBox* criterion_;
    QComboBox* leaf_;
    QComboBox* mode_;
    QLineEdit* coefficients_;
    QDoubleSpinBox* tolerance_;
    QComboBox* weights_;
    QComboBox* control_;
    QSpinBox* meshResolution_;
    PreserveSettings preserve_;
    ViewParameters parameters_;
    bool filling_ = false;
};

} // namespace mv::ui
