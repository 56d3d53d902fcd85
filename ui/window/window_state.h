#pragma once

class QMainWindow;

namespace mv::ui {

// The window's geometry and dock layout in the user's settings. Restoring fits the window to the screen it
// opens on, so a layout saved on a bigger screen does not push it off a smaller one.
// Returns whether a saved dock layout was restored (false on a first start).
bool restoreWindowState(QMainWindow& window);
void saveWindowState(const QMainWindow& window);

} // namespace mv::ui
