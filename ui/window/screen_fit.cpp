#include "ui/window/screen_fit.h"

#include <QGuiApplication>
#include <QScreen>
#include <QWidget>

#include <algorithm>

namespace mv::ui {

void fitToScreen(QWidget& window, bool restored)
{
    const QScreen* screen = QGuiApplication::screenAt(window.geometry().center());
    if (!screen)
        screen = QGuiApplication::primaryScreen();
    if (!screen)
        return;
    const QRect available = screen->availableGeometry();
    // The frame the window manager adds: known once it has decorated the window, a title bar's worth before.
    QSize frame = window.frameGeometry().size() - window.geometry().size();
    if (frame.width() <= 0 && frame.height() <= 0)
        frame = QSize(8, 32);
    const QSize room = available.size() - frame;
    if (!restored) {
        window.resize(room);
        window.move(available.topLeft());
        return;
    }
    window.resize(std::min(window.width(), room.width()), std::min(window.height(), room.height()));
    QRect g = window.frameGeometry();
    g.moveLeft(std::clamp(g.left(), available.left(), std::max(available.left(), available.right() - g.width())));
    g.moveTop(std::clamp(g.top(), available.top(), std::max(available.top(), available.bottom() - g.height())));
    window.move(g.topLeft());
}

} // namespace mv::ui
