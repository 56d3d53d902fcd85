#pragma once
#include "ui/frame/frame_snapshot.h"

#include <QWidget>

#include <array>
#include <vector>

class QTableWidget;

namespace mv::ui {

// The balls of the current frame: centre, R and q are editable; weight, set, and in frames with other elements
// than point balls each element's type (negative ones marked) and a capsule's half-axis or an element's size
// are shown.
class BallsPanel : public QWidget {
    Q_OBJECT
public:
    explicit BallsPanel(QWidget* parent = nullptr);

    // weights: one per ball, or empty when the frame has none (no preservation computed).
    void setSnapshot(const FrameSnapshot& snapshot, const std::vector<double>& weights = {});
    void selectBall(int ball);
    QTableWidget* table() const { return table_; }

    enum Column { Index, Type, X, Y, Z, Radius, Density, Weight, Set, Axis, ColumnCount };

signals:
    // A cell of an editable column was changed by the user to value.
    void ballEdited(int ball, int column, double value);
    void ballSelected(int ball);

private:
    void showShape(int row, const Ball& ball);
    // Widens (never narrows) each column to the texts of the rows in view.
    void widenToRowsInView();

    QTableWidget* table_;
    bool filling_ = false;
    std::vector<std::array<double, ColumnCount>> shown_; // each cell's value as its text shows it; NaN: none yet
};

} // namespace mv::ui
