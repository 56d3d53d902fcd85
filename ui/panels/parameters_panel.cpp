#include "ui/panels/parameters_panel.h"

#include "field/kernel.h"
#include "graph/duty_coefficients.h"

#include "preserve/frame_csv.h"
#include "ui/frame/view_parameters.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QStringList>

#include <cmath>
#include <initializer_list>

namespace mv::ui {

ParametersPanel::ParametersPanel(QWidget* parent)
    : QWidget(parent), kernel_(new QComboBox(this)), threshold_(new QDoubleSpinBox(this)), depth_(new QSpinBox(this)),
      relError_(new QDoubleSpinBox(this)), criterion_(new QComboBox(this)), leaf_(new QComboBox(this)),
      mode_(new QComboBox(this)), coefficients_(new QLineEdit(this)), tolerance_(new QDoubleSpinBox(this)),
      weights_(new QComboBox(this)), control_(new QComboBox(this)), meshResolution_(new QSpinBox(this))
{
    auto* form = new QFormLayout(this);
    for (const std::string& name : kernelNameList())
        kernel_->addItem(QString::fromStdString(name));
    kernel_->setToolTip("f(s), Sect. 2: murakami (1 - s^2)^2 is the paper's");
    threshold_->setRange(1e-4, 100);
    threshold_->setDecimals(4);
    threshold_->setSingleStep(0.01);
    threshold_->setToolTip("T0: the liquid is {F > 0}, F = sum q f(r / R) - T0");
    depth_->setRange(1, kMostOctreeDepth);
    depth_->setToolTip("the octree picture's depth: smallest cell = bounding cube / 2^depth (the octree layer records "
                       "at most 7 levels); a teaching setting that never changes the volume");
    relError_->setRange(1e-5, 1e-2);
    relError_->setDecimals(5);
    relError_->setSingleStep(1e-4);
    relError_->setToolTip("the status bar's V is certified: its proven bounds are refined until their half width is "
                          "at most this, relative (1e-3: V within 0.1 %)");
    criterion_->addItem("tight (Sect. 3.2)", int(Criterion::Tight));
    criterion_->addItem("range (Fig. 2)", int(Criterion::Range));
    criterion_->addItem("interval (Sect. 3.1)", int(Criterion::Interval));
    criterion_->setToolTip("how a cell is decided inside, outside or undetermined: tight bounds each ball's term over "
                           "the cell (the paper's), range only asks whether an influence sphere meets it, interval "
                           "evaluates F's formula in interval arithmetic");
    leaf_->addItem("quadratic", int(LeafRule::Quadratic));
    leaf_->addItem("linear", int(LeafRule::Linear));
    leaf_->addItem("half (the paper's)", int(LeafRule::Half));
    leaf_->setToolTip("undetermined finest cells: quadratic = the plane cut of F's linear model plus the change from "
                      "its Hessian term (error ~h^3); linear = the plane cut alone (~h^2); half = half the cell (~h)");
    form->addRow(new QLabel("<b>Scene</b>", this));
    form->addRow("Kernel", kernel_);
    form->addRow("T0", threshold_);
    form->addRow(new QLabel("<b>Subdivision</b>", this));
    form->addRow("Octree depth", depth_);
    form->addRow("Volume \u00b1", relError_);
    form->addRow("Criterion", criterion_);
    form->addRow("Leaf rule", leaf_);

    mode_->addItem("none", int(PreserveMode::None));
    mode_->addItem("global (Fig. 7)", int(PreserveMode::Global));
    mode_->addItem("local (Fig. 8)", int(PreserveMode::Local));
    mode_->setToolTip(
        "none: the balls move and the volume drifts; global: equal weights in a set; local: G = sum c_s A^s");
    coefficients_->setToolTip("c_0, c_1, ... for local mode (Sect. 4.2), e.g. 4, 4, 2, 0.2; c_0 > 0, all >= 0");
    tolerance_->setRange(1e-7, 0.1);
    tolerance_->setDecimals(7);
    tolerance_->setSingleStep(1e-5);
    tolerance_->setToolTip("relative volume error to reach per set and frame");
    weights_->addItem("walks (the paper's G)", int(WeightScheme::Walks));
    weights_->addItem("hops (BFS distance)", int(WeightScheme::Hops));
    weights_->setToolTip("local mode: c_s by walk counts of A^s, or by the hop distance from the moving balls");
    control_->addItem("R and q (the paper)", int(Control::RQ));
    control_->addItem("q only (Murta and Miller)", int(Control::Q));
    control_->addItem("R only", int(Control::R));
    control_->setToolTip("what mu scales: q alone cannot grow a surface past the influence spheres");
    meshResolution_->setRange(8, 512);
    meshResolution_->setSingleStep(16);
    meshResolution_->setToolTip("isosurface grid: cells along the longest axis (the surface layer, the status bar)");
    form->addRow(new QLabel("<b>Preservation</b>", this));
    form->addRow("Mode", mode_);
    form->addRow("Coefficients", coefficients_);
    form->addRow("Tolerance", tolerance_);
    form->addRow("Weights", weights_);
    form->addRow("Control", control_);
    form->addRow(new QLabel("<b>Surface</b>", this));
    form->addRow("Mesh resolution", meshResolution_);
    // A row's name explains itself too: hovering the word says what hovering the field says.
    for (QWidget* field :
         std::initializer_list<QWidget*>{kernel_, threshold_, depth_, relError_, criterion_, leaf_, mode_,
                                         coefficients_, tolerance_, weights_, control_, meshResolution_})
        if (QWidget* label = form->labelForField(field))
            label->setToolTip(field->toolTip());

    connect(kernel_, &QComboBox::currentTextChanged, this, [this](const QString& k) {
        if (!filling_)
            emit kernelEdited(k);
    });
    connect(threshold_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double t) {
        if (!filling_)
            emit thresholdEdited(t);
    });
    auto changed = [this] {
        if (filling_)
            return;
        parameters_ = viewParameters();
        emit viewParametersChanged(parameters_);
    };
    connect(depth_, qOverload<int>(&QSpinBox::valueChanged), this, changed);
    connect(relError_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, changed);
    connect(criterion_, qOverload<int>(&QComboBox::currentIndexChanged), this, changed);
    connect(leaf_, qOverload<int>(&QComboBox::currentIndexChanged), this, changed);
    connect(weights_, qOverload<int>(&QComboBox::currentIndexChanged), this, changed);
    connect(control_, qOverload<int>(&QComboBox::currentIndexChanged), this, changed);
    connect(meshResolution_, &QSpinBox::editingFinished, this, changed);
    connect(mode_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { emitPreserve(); });
    connect(tolerance_, &QDoubleSpinBox::editingFinished, this, [this] { emitPreserve(); });
    connect(coefficients_, &QLineEdit::editingFinished, this, [this] { emitPreserve(); });
    setViewParameters(parameters_);
}

void ParametersPanel::emitPreserve()
{
    if (filling_)
        return;
    PreserveSettings p = preserve_;
    p.mode = PreserveMode(mode_->currentData().toInt());
    p.tolerance = tolerance_->value();
    const auto parsed = parseCoefficientList(coefficients_->text().toStdString());
    const bool valid = parsed && !coefficientProblem(*parsed);
    const std::vector<double> c = parsed ? *parsed : std::vector<double>{};
    coefficients_->setStyleSheet(valid ? "" : "background: #f6d0d0");
    coefficients_->setToolTip(valid ? "c_0, c_1, ... for local mode (Sect. 4.2), e.g. 4, 4, 2, 0.2"
                                    : "not used: give finite numbers >= 0 separated by commas, with c_0 > 0");
    if (valid)
        p.coefficients = c;
    if (p.mode == preserve_.mode && p.tolerance == preserve_.tolerance && p.coefficients == preserve_.coefficients)
        return;
    preserve_ = p;
    emit preserveEdited(p);
}

void ParametersPanel::setScene(const Scene& scene)
{
    filling_ = true;
    kernel_->setCurrentText(QString::fromStdString(scene.kernel));
    threshold_->setValue(scene.threshold);
    preserve_ = scene.preserve;
    mode_->setCurrentIndex(mode_->findData(int(scene.preserve.mode)));
    tolerance_->setValue(scene.preserve.tolerance);
    QStringList c;
    for (double v : scene.preserve.coefficients)
        c << QString::fromStdString(exactNumber(v)); // shortest text that reads back the same
    coefficients_->setText(c.join(", "));
    coefficients_->setStyleSheet("");
    filling_ = false;
}

void ParametersPanel::setViewParameters(const ViewParameters& p)
{
    filling_ = true;
    parameters_ = p;
    depth_->setValue(p.subdivision.depth);
    relError_->setValue(p.relError);
    criterion_->setCurrentIndex(criterion_->findData(int(p.subdivision.criterion)));
    leaf_->setCurrentIndex(leaf_->findData(int(p.subdivision.leaf)));
    weights_->setCurrentIndex(weights_->findData(int(p.weights)));
    control_->setCurrentIndex(control_->findData(int(p.control)));
    meshResolution_->setValue(p.meshResolution);
    filling_ = false;
}

ViewParameters ParametersPanel::viewParameters() const
{
    ViewParameters p = parameters_;
    p.subdivision.depth = depth_->value();
    p.relError = relError_->value();
    p.subdivision.criterion = Criterion(criterion_->currentData().toInt());
    p.subdivision.leaf = LeafRule(leaf_->currentData().toInt());
    p.weights = WeightScheme(weights_->currentData().toInt());
    p.control = Control(control_->currentData().toInt());
    p.meshResolution = meshResolution_->value();
    return p;
}

} // namespace mv::ui
