#pragma once
class QWidget;

namespace mv::ui {

// Keeps a top-level window within its screen's available geometry, frame included. With restored false (a
// first start, no saved geometry) it fills that area; otherwise it is shrunk and moved only as far as needed.
void fitToScreen(QWidget& window, bool restored);

} // namespace mv::ui
