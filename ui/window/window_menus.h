#pragma once
#include "ui/frame/view_parameters.h"
#include "ui/view/layer.h"

#include <QObject>
#include <QString>

#include <array>
#include <vector>

class QAction;
class QDockWidget;
class QMenu;

namespace mv::ui {

// Help > Mouse and keys: the mouse's gestures and every shortcut of the window, as rich text.
QString mouseAndKeysText();

class ExportController;
class LectureMode;
class MainWindow;

// The window's menus and its layers toolbar: File, Edit, View (layers, camera, full screen, criteria,
// preservation, the panels), Lecture, Export and Help, with the standard shortcuts.
class WindowMenus : public QObject {
    Q_OBJECT
public:
    WindowMenus(MainWindow& window, LectureMode& lecture, ExportController& exports);

    // Checkable, named layer_NAME (layerName): the view's layers as the user sees them.
    QAction* layer(Layer layer) const { return layers_[size_t(layer)]; }
    QAction* preserve() const { return preserve_; }
    QMenu* recentMenu() const { return recent_; }
    // The panels' show and hide toggles, at the end of the View menu.
    void addPanelToggles(const std::vector<QDockWidget*>& docks);

private:
    void createFileMenu();
    void createEditMenu();
    void createViewMenu();
    void createHelpMenu();

    MainWindow& window_;
    std::array<QAction*, kLayerCount> layers_{};
    QAction* preserve_ = nullptr;
    QMenu* recent_ = nullptr;
    QMenu* view_ = nullptr;
};

} // namespace mv::ui
