#include "ui/parameters_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

namespace mv::ui {

ParametersPanel::ParametersPanel(QWidget* parent)
    : QWidget(parent), kernel_(new QComboBox(this)), threshold_(new QDoubleSpinBox(this)), depth_(new QSpinBox(this)),
      relError_(new QDoubleSpinBox(this)), criterion_(new QComboBox(this)), leaf_(new QComboBox(this))
{
    auto* form = new QFormLayout(this);
    kernel_->addItems({"murakami", "wyvill", "nishimura"});
    kernel_->setToolTip("f(s), Sect. 2: murakami (1 - s^2)^2 is the paper's");
    threshold_->setRange(1e-4, 100);
    threshold_->setDecimals(4);
    threshold_->setSingleStep(0.01);
    threshold_->setToolTip("T0: the liquid is {F > 0}, F = sum q f(r / R) - T0");
    depth_->setRange(1, 10);
    depth_->setToolTip("smallest cell = bounding cube / 2^depth (the octree layer records at most 7 levels)");
    relError_->setRange(0, 0.1);
    relError_->setDecimals(6);
    relError_->setSingleStep(1e-4);
    relError_->setSpecialValueText("off (use depth)");
    relError_->setToolTip("> 0: refine the volume until this estimated relative error; the depth is then chosen");
    criterion_->addItem("tight (Sect. 3.2)", int(Criterion::Tight));
    criterion_->addItem("range (Fig. 2)", int(Criterion::Range));
    criterion_->addItem("interval (Sect. 3.1)", int(Criterion::Interval));
    leaf_->addItem("linear", int(LeafRule::Linear));
    leaf_->addItem("half (the paper's)", int(LeafRule::Half));
    form->addRow(new QLabel("<b>Scene</b>", this));
    form->addRow("Kernel", kernel_);
    form->addRow("T0", threshold_);
    form->addRow(new QLabel("<b>Subdivision</b>", this));
    form->addRow("Depth", depth_);
    form->addRow("Rel. error", relError_);
    form->addRow("Criterion", criterion_);
    form->addRow("Leaf rule", leaf_);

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
    setViewParameters(parameters_);
}

void ParametersPanel::setScene(const Scene& scene)
{
    filling_ = true;
    kernel_->setCurrentText(QString::fromStdString(scene.kernel));
    threshold_->setValue(scene.threshold);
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
    filling_ = false;
}

ViewParameters ParametersPanel::viewParameters() const
{
    ViewParameters p = parameters_;
    p.subdivision.depth = depth_->value();
    p.relError = relError_->value();
    p.subdivision.criterion = Criterion(criterion_->currentData().toInt());
    p.subdivision.leaf = LeafRule(leaf_->currentData().toInt());
    return p;
}

} // namespace mv::ui
