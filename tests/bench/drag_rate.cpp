#include "bench/drag_rate.h"

#include "ui/window/main_window.h"

#include <QApplication>
#include <QElapsedTimer>

#include <cmath>

namespace mv::ui {

double measureDragRate(MainWindow& window, int ball, int steps)
{
    const auto& balls = window.snapshot().balls;
    if (ball < 0 || size_t(ball) >= balls.size() || steps <= 0)
        return 0;
    window.selectBall(ball);
    const Vec3 start = balls[size_t(ball)].center;
    const double r = 0.5 * balls[size_t(ball)].radius;
    QApplication::processEvents();
    QElapsedTimer timer;
    timer.start();
    window.beginDrag();
    for (int k = 1; k <= steps; ++k) {
        const double a = 2 * M_PI * k / steps;
        window.moveBall(ball, start + Vec3(r * std::sin(a), 0, r * (1 - std::cos(a))));
        // The redraw is queued for the event loop, as a mouse move's is.
        QApplication::processEvents();
    }
    const double seconds = timer.nsecsElapsed() * 1e-9;
    window.endDrag();
    return seconds > 0 ? steps / seconds : 0;
}

} // namespace mv::ui
