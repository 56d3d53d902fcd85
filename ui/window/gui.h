#pragma once
#include <string>

// The window's entry points: runGui for app/, runWindow for the UI tests. No Qt in this header.
namespace mv::ui {

struct GuiOptions {
    std::string scenePath;      // opened at start; empty: an empty scene
    std::string screenshotPath; // non-empty: save a screenshot of the whole window, and quit
    std::string bundledFolder;  // the bundled scenes' folder, where the window suggests writing nothing
    int frame = 0;              // shown first
    std::string layers;         // non-empty: the layers shown, as for metavol render --layers
    std::string raiseDock;      // non-empty: bring this panel to the front (balls, components, matrices, ...)
    int lectureStep = 0;        // > 0: open in lecture mode at this step (1..6)
    bool preserve = true;       // false: frames and drags without volume preservation
    bool waitForSeries = true;  // a screenshot waits for the preserved frames (at most a minute)
};

// Runs the window until it is closed; returns the exit code. Throws Error when there is no display.
int runGui(int argc, char** argv, const GuiOptions& options);

// The same in the QApplication that exists (tests): opens the scene, shapes the window by the options and runs
// it until it is closed; a batch run screenshots, and closes the window itself.
int runWindow(const GuiOptions& options);

} // namespace mv::ui
