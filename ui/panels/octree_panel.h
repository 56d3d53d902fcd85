#pragma once
#include "ui/frame/frame_snapshot.h"
#include "ui/view/section_plane.h"
#include "volume/cell_inspection.h"

#include <QWidget>

class QComboBox;
class QLabel;
class QSlider;
class QTableWidget;
class QPushButton;

namespace mv::ui {

// The subdivision as numbers: cells per level and state, the depth limit the view shows (the debugger
// steps through it level by level), and the picked cell's box, enclosure, kept balls and sampled F.
class OctreePanel : public QWidget {
    Q_OBJECT
public:
    explicit OctreePanel(QWidget* parent = nullptr);

    void setSnapshot(const FrameSnapshot& snapshot);
    // The cell picked in the view (index into the snapshot's cells), with core's inspection of it.
    void showCell(const FrameSnapshot& snapshot, int cell, const CellInspection& inspection);
    void clearCell();
    void setDepthLimit(int level);
    int depthLimit() const;
    // The section plane chosen: an axis (or none) and a position slider.
    void setSection(const SectionPlane& section);
    SectionPlane section() const;
    // The picked cell's description as shown (rich text).
    QString cellText() const;

signals:
    void depthLimitChanged(int level);
    void sectionChanged(const mv::ui::SectionPlane& section);

private:
    QTableWidget* table_;
    QSlider* slider_;
    QLabel* sliderLabel_;
    QPushButton* previous_;
    QPushButton* next_;
    QLabel* cellText_;
    QComboBox* sectionAxis_;
    QSlider* sectionPosition_;
};

} // namespace mv::ui
