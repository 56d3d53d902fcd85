#pragma once

namespace mv::ui {

class MainWindow;

// Moves `ball` around a small circle `steps` times through the same path as a mouse drag (edit, re-solve,
// snapshot, redraw) and returns the updates per second; 0 for a ball the frame does not have.
double measureDragRate(MainWindow& window, int ball, int steps);

} // namespace mv::ui
