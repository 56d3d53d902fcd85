#include "ui/panels/octree_panel.h"

#include "ui/frame/number_format.h"
#include "ui/view/palette.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include <array>
#include <cmath>
#include <utility>

namespace mv::ui {

namespace {

void setCount(QTableWidget* table, int row, int column, uint64_t v)
{
    const QString text = QString::number(qulonglong(v));
    if (QTableWidgetItem* item = table->item(row, column)) {
        if (item->text() != text)
            item->setText(text);
        return;
    }
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    table->setItem(row, column, item);
}

QString colourHeader(const QString& text, const Rgb& c)
{
    return QString("<span style='color:%1'>&#9632;</span> %2").arg(QColor::fromRgbF(c[0], c[1], c[2]).name(), text);
}

} // namespace

OctreePanel::OctreePanel(QWidget* parent)
    : QWidget(parent), table_(new QTableWidget(this)), slider_(new QSlider(Qt::Horizontal, this)),
      sliderLabel_(new QLabel(this)), previous_(new QPushButton("< level", this)),
      next_(new QPushButton("level >", this)), cellText_(new QLabel(this)), sectionAxis_(new QComboBox(this)),
      sectionPosition_(new QSlider(Qt::Horizontal, this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* stepRow = new QHBoxLayout;
    stepRow->addWidget(new QLabel("Show levels up to", this));
    stepRow->addWidget(slider_, 1);
    stepRow->addWidget(sliderLabel_);
    layout->addLayout(stepRow);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(previous_);
    buttons->addWidget(next_);
    layout->addLayout(buttons);
    // A section through the octree: the cells between the camera and the plane go, so the inside shows.
    auto* sectionRow = new QHBoxLayout;
    sectionRow->addWidget(new QLabel("Section", this));
    sectionAxis_->setObjectName("sectionAxis");
    sectionAxis_->addItems({"none", "x", "y", "z"});
    sectionAxis_->setToolTip("Cut the octree (and the surface) with a plane normal to this axis");
    sectionPosition_->setObjectName("sectionPosition");
    sectionPosition_->setRange(0, 100);
    sectionPosition_->setValue(50);
    sectionPosition_->setEnabled(false);
    sectionPosition_->setToolTip("Where the plane crosses the octree's cube");
    sectionRow->addWidget(sectionAxis_);
    sectionRow->addWidget(sectionPosition_, 1);
    layout->addLayout(sectionRow);
    const auto emitSection = [this] {
        sectionPosition_->setEnabled(sectionAxis_->currentIndex() > 0);
        emit sectionChanged(section());
    };
    connect(sectionAxis_, qOverload<int>(&QComboBox::currentIndexChanged), this, emitSection);
    connect(sectionPosition_, &QSlider::valueChanged, this, emitSection);
    layout->addWidget(table_, 1);
    cellText_->setTextFormat(Qt::RichText);
    cellText_->setWordWrap(true);
    cellText_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    cellText_->setText("<i>Ctrl+click a cell in the view (octree layer on) to inspect it.</i>");
    // The picked cell's description scrolls when the dock is short rather than losing its last lines.
    auto* cellScroll = new QScrollArea(this);
    cellScroll->setWidget(cellText_);
    cellScroll->setWidgetResizable(true);
    cellScroll->setFrameShape(QFrame::NoFrame);
    cellText_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    layout->addWidget(cellScroll, 1);

    table_->setColumnCount(5);
    // Short headers that a narrow dock never cuts; each says its whole name on hover.
    const std::array<std::pair<const char*, const char*>, 5> columns{{{"level", "the octree level (0: the root cube)"},
                                                                      {"in", "cells proven inside the liquid"},
                                                                      {"undet.", "undetermined cells"},
                                                                      {"split", "cells split into eight"},
                                                                      {"out", "cells proven outside"}}};
    for (int c = 0; c < int(columns.size()); ++c) {
        auto* header = new QTableWidgetItem(columns[size_t(c)].first);
        header->setToolTip(columns[size_t(c)].second);
        table_->setHorizontalHeaderItem(c, header);
    }
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    slider_->setRange(0, 0);
    slider_->setPageStep(1);
    connect(slider_, &QSlider::valueChanged, this, [this](int level) {
        sliderLabel_->setText(QString::number(level));
        emit depthLimitChanged(level);
    });
    connect(previous_, &QPushButton::clicked, this, [this] { slider_->setValue(slider_->value() - 1); });
    connect(next_, &QPushButton::clicked, this, [this] { slider_->setValue(slider_->value() + 1); });
}

void OctreePanel::setSnapshot(const FrameSnapshot& snapshot)
{
    const auto& levels = snapshot.levels;
    table_->setRowCount(int(levels.size()) + 1);
    RecordedLevel total;
    for (size_t l = 0; l < levels.size(); ++l) {
        const RecordedLevel& c = levels[l];
        setCount(table_, int(l), 0, l);
        setCount(table_, int(l), 1, c.inside);
        setCount(table_, int(l), 2, c.undetermined);
        setCount(table_, int(l), 3, c.split);
        setCount(table_, int(l), 4, c.outside);
        total.inside += c.inside;
        total.undetermined += c.undetermined;
        total.split += c.split;
        total.outside += c.outside;
    }
    const int last = int(levels.size());
    if (!table_->item(last, 0) || table_->item(last, 0)->text() != "all") {
        auto* label = new QTableWidgetItem("all");
        label->setFlags(label->flags() & ~Qt::ItemIsEditable);
        table_->setItem(last, 0, label);
    }
    setCount(table_, last, 1, total.inside);
    setCount(table_, last, 2, total.undetermined);
    setCount(table_, last, 3, total.split);
    setCount(table_, last, 4, total.outside);

    const int deepest = std::max(0, int(levels.size()) - 1);
    const bool wasAtEnd = slider_->value() >= slider_->maximum();
    const QSignalBlocker block(slider_);
    slider_->setRange(0, deepest);
    if (wasAtEnd)
        slider_->setValue(deepest);
    sliderLabel_->setText(QString::number(slider_->value()));
}

void OctreePanel::showCell(const FrameSnapshot& snapshot, int index, const CellInspection& c)
{
    if (index < 0 || size_t(index) >= snapshot.octree.cells.size()) {
        clearCell();
        return;
    }
    const OctreeCell& cell = snapshot.octree.cells[size_t(index)];
    QString balls;
    for (size_t k = 0; k < c.balls.size() && k < 40; ++k)
        balls += (k ? ", " : "") + QString::number(c.balls[k]);
    if (c.balls.size() > 40)
        balls += ", ...";
    const Rgb colour = cell.state == CellState::Inside    ? kInsideColour
                       : cell.state == CellState::Outside ? kOutsideColour
                                                          : kUndeterminedColour;
    const QString state = cell.split ? "undetermined, split" : toString(cell.state);
    // A finest undetermined cell counts the leaf rule's fraction of its volume as liquid (Sect. 3).
    const QString leaf = cell.state == CellState::Undetermined && !cell.split
                             ? QString("<br>leaf estimate (%1 rule): %2% of the cell counted as liquid"
                                       "<br>certified: between %3% and %4% of the cell is liquid")
                                   .arg(toString(snapshot.leaf))
                                   .arg(100 * cell.fraction, 0, 'f', 1)
                                   .arg(100 * cell.certified.lo, 0, 'f', 2)
                                   .arg(100 * cell.certified.hi, 0, 'f', 2)
                             : QString();
    cellText_->setText(QString("<b>cell %1</b>, level %2: %3<br>"
                               "box [%4, %5] x [%6, %7] x [%8, %9]<br>"
                               "inclusion [lb, ub] = [%10, %11]<br>"
                               "F sampled inside (9<sup>3</sup> points): [%12, %13]<br>"
                               "balls kept (%14): %15%16")
                           .arg(index)
                           .arg(cell.level)
                           .arg(colourHeader(state, colour))
                           .arg(humanText(cell.box.lo.x()), humanText(cell.box.hi.x()), humanText(cell.box.lo.y()),
                                humanText(cell.box.hi.y()), humanText(cell.box.lo.z()), humanText(cell.box.hi.z()))
                           .arg(humanText(cell.enclosure.lo), humanText(cell.enclosure.hi), humanText(c.sampled.lo),
                                humanText(c.sampled.hi))
                           .arg(c.balls.size())
                           .arg(balls.isEmpty() ? QString("none") : balls)
                           .arg(leaf));
}

QString OctreePanel::cellText() const
{
    return cellText_->text();
}

void OctreePanel::clearCell()
{
    cellText_->setText("<i>Ctrl+click a cell in the view (octree layer on) to inspect it.</i>");
}

void OctreePanel::setDepthLimit(int level)
{
    slider_->setValue(level);
}

int OctreePanel::depthLimit() const
{
    return slider_->value();
}

void OctreePanel::setSection(const SectionPlane& section)
{
    sectionAxis_->setCurrentIndex(section.enabled() ? section.axis + 1 : 0);
    sectionPosition_->setValue(int(std::lround(section.position * 100)));
}

SectionPlane OctreePanel::section() const
{
    SectionPlane s;
    s.axis = sectionAxis_->currentIndex() - 1;
    s.position = sectionPosition_->value() / 100.0;
    return s;
}

} // namespace mv::ui
