#include "ui/panels/balls_panel.h"

#include "ui/view/palette.h"

#include <QFontMetrics>
#include <QHeaderView>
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

} // namespace

BallsPanel::BallsPanel(QWidget* parent) : QWidget(parent), table_(new QTableWidget(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(table_);
    table_->setColumnCount(ColumnCount);
    table_->setHorizontalHeaderLabels({"#", "x", "y", "z", "R", "q", "weight", "set", "half-axis"});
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
        shown_.assign(size_t(rows), {});
        for (auto& row : shown_)
            row.fill(std::nan(""));
    }
    table_->setColumnHidden(Weight, weights.empty());
    const bool capsules = anyCapsule(snapshot.balls);
    table_->setColumnHidden(Axis, !capsules);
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
        if (capsules)
            showAxis(r, b);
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

// The segment is centre +- axis; it moves with the centre and does not turn (not editable here).
void BallsPanel::showAxis(int row, const Ball& b)
{
    const QString text =
        b.isCapsule()
            ? QString("%1, %2, %3").arg(b.axis.x(), 0, 'g', 6).arg(b.axis.y(), 0, 'g', 6).arg(b.axis.z(), 0, 'g', 6)
            : QString("point");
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
