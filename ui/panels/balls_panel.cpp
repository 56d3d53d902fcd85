#include "ui/panels/balls_panel.h"

#include "ui/view/palette.h"

#include <QBrush>
#include <QFontMetrics>
#include <QHeaderView>
#include <QStringList>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace mv::ui {

namespace {

QTableWidgetItem* numberItem(double v, bool editable)
{
    auto* item = new QTableWidgetItem(QString::number(v, 'g', 10));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    if (!editable)
        item->setFlags(item->flags() & ~Qt::ItemIsEditable);
    return item;
}

QColor toQColor(const Rgb& c)
{
    return QColor::fromRgbF(c[0], c[1], c[2]);
}

QString triple(const Vec3& v, int components = 3)
{
    QStringList parts;
    for (int k = 0; k < components; ++k)
        parts << QString::number(v[k], 'g', 6);
    return parts.join(", ");
}

// A capsule's half-axis, a plane's or cube's half sizes, an ellipsoid's stretch; "point" for a ball.
QString shapeText(const Ball& b)
{
    switch (b.type()) {
    case Shape::Ball: break;
    case Shape::Capsule: return triple(b.axis);
    case Shape::Plane: return triple(b.size, 2);
    case Shape::Ellipsoid:
    case Shape::Cube: return triple(b.size);
    }
    return "point";
}

QString shapeTip(const Ball& b)
{
    QString tip;
    switch (b.type()) {
    case Shape::Ball: tip = "A point ball: its region is the sphere of radius R."; break;
    case Shape::Capsule: tip = "A capsule: the half-axis a, its segment centre - a .. centre + a."; break;
    case Shape::Plane: tip = "A plane: half sizes x, y of its rectangle."; break;
    case Shape::Ellipsoid: tip = "An ellipsoid: stretch along its local x, y, z."; break;
    case Shape::Cube: tip = "A cube: half sizes x, y, z of its box."; break;
    }
    if (b.type() != Shape::Ball && b.type() != Shape::Capsule) {
        const auto& q = b.rotation;
        tip += QString(" Rotation [w, x, y, z] = [%1, %2, %3, %4].")
                   .arg(q.w(), 0, 'g', 6)
                   .arg(q.x(), 0, 'g', 6)
                   .arg(q.y(), 0, 'g', 6)
                   .arg(q.z(), 0, 'g', 6);
    }
    if (b.isNegative())
        tip += " Negative (q < 0): it carves the liquid and joins no set.";
    return tip;
}

} // namespace

BallsPanel::BallsPanel(QWidget* parent) : QWidget(parent), table_(new QTableWidget(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(table_);
    table_->setColumnCount(ColumnCount);
    table_->setHorizontalHeaderLabels({"#", "type", "x", "y", "z", "R", "q", "weight", "set", "half-axis"});
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::AnyKeyPressed);

    connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (filling_)
            return;
        const int column = item->column();
        if (column < X || column > Density)
            return;
        if (size_t(item->row()) < shown_.size())
            shown_[size_t(item->row())][size_t(column)] = std::nan(""); // the text is the user's now
        bool ok = false;
        const double v = item->text().toDouble(&ok);
        // A value that does not parse is handed on as NaN, so the window refuses it in one place.
        emit ballEdited(item->row(), column, ok ? v : std::nan(""));
    });
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row, int, int previousRow, int) {
        if (!filling_ && row != previousRow && row >= 0)
            emit ballSelected(row);
    });
}

void BallsPanel::setSnapshot(const FrameSnapshot& snapshot, const std::vector<double>& weights)
{
    filling_ = true;
    const int rows = int(snapshot.balls.size());
    const bool reshaped = rows != table_->rowCount();
    if (reshaped) {
        table_->setRowCount(rows);
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < ColumnCount; ++c)
                table_->setItem(r, c, numberItem(0, c >= X && c <= Density));
        for (int r = 0; r < rows; ++r) {
            // Texts, not numbers: read from the left, and empty until a frame with elements fills them.
            for (int c : {int(Type), int(Axis)}) {
                table_->item(r, c)->setText("");
                table_->item(r, c)->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
            }
        }
        shown_.assign(size_t(rows), {});
        for (auto& row : shown_)
            row.fill(std::nan(""));
    }
    table_->setColumnHidden(Weight, weights.empty());
    // Frames of point balls alone, most of them, keep the table as narrow as it was.
    const bool capsules = anyCapsule(snapshot.balls);
    const bool shapes = capsules || anyElement(snapshot.balls);
    const bool sized = std::any_of(snapshot.balls.begin(), snapshot.balls.end(),
                                   [](const Ball& b) { return b.type() != Shape::Ball && b.type() != Shape::Capsule; });
    table_->setColumnHidden(Type, !shapes);
    table_->setColumnHidden(Axis, !capsules && !sized); // negative point balls alone have no size to show
    const QString axisHeader = sized ? "half-axis / size" : "half-axis";
    if (table_->horizontalHeaderItem(Axis)->text() != axisHeader)
        table_->horizontalHeaderItem(Axis)->setText(axisHeader);
    // Only changed values are formatted: a drag updates the table at every mouse move, and 10,000 rows of
    // numbers cost more to format than the rest of the update.
    auto set = [this](int r, int c, double v) {
        double& shown = shown_[size_t(r)][size_t(c)];
        if (shown == v)
            return false;
        shown = v;
        table_->item(r, c)->setText(QString::number(v, 'g', 10));
        return true;
    };
    for (int r = 0; r < rows; ++r) {
        const Ball& b = snapshot.balls[size_t(r)];
        set(r, Index, r);
        set(r, X, b.center.x());
        set(r, Y, b.center.y());
        set(r, Z, b.center.z());
        set(r, Radius, b.radius);
        set(r, Density, b.density);
        if (!weights.empty())
            set(r, Weight, size_t(r) < weights.size() ? weights[size_t(r)] : 0.0);
        const uint32_t s = size_t(r) < snapshot.setOf.size() ? snapshot.setOf[size_t(r)] : 0;
        if (set(r, Set, double(s + 1))) {
            QTableWidgetItem* setItem = table_->item(r, Set);
            setItem->setBackground(toQColor(setColour(s)));
            setItem->setForeground(Qt::white);
        }
        if (shapes)
            showShape(r, b);
    }
    // Adjusted R and q have more digits than the file's; small tables follow them, large ones widen to the rows
    // in view (a whole pass over thousands of rows at every drag step would cost more than the step).
    if (reshaped || rows <= 200)
        table_->resizeColumnsToContents();
    else
        widenToRowsInView();
    filling_ = false;
}

void BallsPanel::widenToRowsInView()
{
    const int first = std::max(0, table_->rowAt(0));
    int last = table_->rowAt(table_->viewport()->height() - 1);
    if (last < 0)
        last = std::min(table_->rowCount() - 1, first + 50);
    const QFontMetrics metrics(table_->font());
    constexpr int kPadding = 14; // the cell's margins and grid line
    for (int c = 0; c < table_->columnCount() - 1; ++c) {
        int widest = 0;
        for (int r = first; r <= last; ++r)
            if (const QTableWidgetItem* item = table_->item(r, c))
                widest = std::max(widest, metrics.horizontalAdvance(item->text()) + kPadding);
        if (widest > table_->columnWidth(c))
            table_->setColumnWidth(c, widest);
    }
}

// The segment is centre +- axis; it moves with the centre and does not turn, and no size is edited here.
void BallsPanel::showShape(int row, const Ball& b)
{
    const QString type = b.isNegative() ? QString("neg. ") + toString(b.type()) : QString(toString(b.type()));
    QTableWidgetItem* typeItem = table_->item(row, Type);
    if (typeItem->text() != type) {
        typeItem->setText(type);
        typeItem->setForeground(b.isNegative() ? QBrush(toQColor(kNegativeColour)) : QBrush());
    }
    // A turning track changes the rotation the tip reads out.
    if (const QString tip = shapeTip(b); typeItem->toolTip() != tip) {
        typeItem->setToolTip(tip);
        table_->item(row, Axis)->setToolTip(tip);
    }
    const QString text = shapeText(b);
    QTableWidgetItem* item = table_->item(row, Axis);
    if (item->text() != text)
        item->setText(text);
}

void BallsPanel::selectBall(int ball)
{
    filling_ = true;
    if (ball >= 0 && ball < table_->rowCount()) {
        table_->setCurrentCell(ball, 0);
        table_->scrollToItem(table_->item(ball, 0));
    } else {
        table_->clearSelection();
    }
    filling_ = false;
}

} // namespace mv::ui
