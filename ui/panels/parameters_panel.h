#pragma once
#include "scene/scene.h"
#include "ui/frame/view_parameters.h"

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

    // For tests: main_window_test sets the preservation mode, coefficients and control through these and
    // checks that they apply live (undoable scene edits, or a re-run of the series).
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
