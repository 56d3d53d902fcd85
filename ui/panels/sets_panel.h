#pragma once
#include "ui/frame/frame_snapshot.h"

#include <QWidget>

class QListWidget;

namespace mv::ui {

// The frame's sets: the connected components of the metaball graph (Sect. 4.1), in the view's colours.
class SetsPanel : public QWidget {
    Q_OBJECT
public:
    explicit SetsPanel(QWidget* parent = nullptr);
    void setSnapshot(const FrameSnapshot& snapshot);
    QListWidget* list() const { return list_; }

signals:
    // The first ball of the chosen set.
    void ballSelected(int ball);

private:
    QListWidget* list_;
    Partition sets_;
};

} // namespace mv::ui
