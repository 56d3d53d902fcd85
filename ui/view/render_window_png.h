#pragma once
#include <string>

class vtkRenderWindow;

namespace mv::ui {

// The render window's picture as a PNG, written atomically; throws IoError naming the path when it cannot.
// Used by the window's screenshots and by `metavol render`, so both write the same bytes.
void writeRenderWindowPng(vtkRenderWindow* window, const std::string& path);

} // namespace mv::ui
