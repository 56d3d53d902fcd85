#include "ui/window/window_state.h"

#include "ui/window/screen_fit.h"

#include <QMainWindow>
#include <QSettings>

namespace mv::ui {

namespace {
constexpr const char* kGeometryKey = "window/geometry";
constexpr const char* kStateKey = "window/state";
} // namespace

bool restoreWindowState(QMainWindow& window)
{
    QSettings settings;
    const QByteArray geometry = settings.value(kGeometryKey).toByteArray();
    if (!geometry.isEmpty())
        window.restoreGeometry(geometry);
    const QByteArray state = settings.value(kStateKey).toByteArray();
    fitToScreen(window, !geometry.isEmpty());
    return !state.isEmpty() && window.restoreState(state);
}

void saveWindowState(const QMainWindow& window)
{
    QSettings settings;
    settings.setValue(kGeometryKey, window.saveGeometry());
    settings.setValue(kStateKey, window.saveState());
}

} // namespace mv::ui
