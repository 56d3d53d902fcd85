#pragma once
#include <QObject>
#include <QString>

class QMenu;
class QWidget;

namespace mv::ui {

class ErrorReport;
class MainWindow;
class ViewWidget;

// The Export menu: screenshots, the frame's mesh, the ParaView time series and the animate tables, each
// written atomically from what the window shows. The ...To functions are the menu's work without its dialogs;
// each reports an error (ErrorReport) and returns false when it cannot write.
class ExportController : public QObject {
    Q_OBJECT
public:
    ExportController(MainWindow& window, ViewWidget& view, ErrorReport& errors);

    void addActions(QMenu* menu);

    bool viewScreenshotTo(const QString& path);                    // the 3D picture alone
    bool widgetScreenshotTo(QWidget* widget, const QString& path); // a panel or the whole window
    bool meshTo(const QString& path);                              // the shown frame's isosurface (.vtp .ply .obj .stl)
    bool seriesTo(const QString& directory);                       // every preserved frame, metavol.pvd, volumes.csv
    // animate's --csv and --params tables, written together; an empty path leaves its table out.
    bool csvTo(const QString& setsPath, const QString& ballsPath);
    // The preserved animation as an Ogg Theora video (.ogv), with the view's layers and camera, 720 pixels
    // high at the view's aspect; with progress and Cancel (false when cancelled or failed).
    bool videoTo(const QString& path);

private:
    // name in the window's work folder: the dialogs' suggestion.
    QString suggested(const QString& name) const;

    MainWindow& window_;
    ViewWidget& view_;
    ErrorReport& errors_;
};

} // namespace mv::ui
