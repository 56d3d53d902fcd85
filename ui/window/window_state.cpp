#include "ui/window/window_state.h"

#include "ui/window/screen_fit.h"

#include <QMainWindow>
#include <QSettings>

namespace mv::ui {

namespace {
constexpr const char* kGeometryKey = "window/geometry";
constexpr const char* kStateKey = "window/state";
// The docks' layout version: a layout saved by a window whose docks stood elsewhere (the volume plot in a strip
// under the view) is not restored, so that a user gets the current layout once.
constexpr int kLayoutVersion = 2;
} // namespace

bool restoreWindowState(QMainWindow& window)
{
    QSettings settings;
    const QByteArray geometry = settings.value(kGeometryKey).toByteArray();
    if (!geometry.isEmpty())
        window.restoreGeometry(geometry);
    const QByteArray state = settings.value(kStateKey).toByteArray();
    fitToScreen(window, !geometry.isEmpty());
    return !state.isEmpty() && window.restoreState(state, kLayoutVersion);
}

void saveWindowState(const QMainWindow& window)
{
    QSettings settings;
    settings.setValue(kGeometryKey, window.saveGeometry());
    settings.setValue(kStateKey, window.saveState(kLayoutVersion));
}

} // namespace mv::ui
