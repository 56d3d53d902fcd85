#pragma once
#include "preserve/animation.h"
#include "ui/frame/frame_snapshot.h"

#include <QWidget>

#include <string>
#include <vector>

class QTabWidget;
class QLabel;

namespace mv::ui {

// The paper's matrices for the shown frame as heat-mapped tables labelled with ball numbers: A (Sect. 4.1),
// C = I + A + ... + A^(n-1), C in block form (balls grouped by set), G = sum c_s A^s (Sect. 4.2) and the
// weights. Past 64 balls A and the weights become an image with the value under the mouse.
class MatricesPanel : public QWidget {
    Q_OBJECT
public:
    explicit MatricesPanel(QWidget* parent = nullptr);

    // coefficients: the scene's c_0, c_1, ... for G; result (may be null): the weights of the frame.
    void setFrame(const FrameSnapshot& snapshot, const std::vector<double>& coefficients, const FrameResult* result);
    QTabWidget* tabs() const { return tabs_; }

private:
    QTabWidget* tabs_;
    std::vector<std::pair<uint32_t, uint32_t>> edges_;
    size_t balls_ = size_t(-1);
    std::vector<double> weights_;
    std::vector<double> coefficients_;
};

} // namespace mv::ui
