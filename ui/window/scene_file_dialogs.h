#pragma once
#include <QString>

class QWidget;

namespace mv::ui {

// The questions the window asks around a scene file, each a standard dialog.
enum class UnsavedAnswer { Save, Discard, Cancel };
UnsavedAnswer askAboutUnsavedChanges(QWidget* parent);
// The file to open, starting beside the current one; empty when the user cancels.
QString askOpenPath(QWidget* parent, const QString& current);
// The file to save the scene to, suggested in folder under the current file's name; empty when the user cancels.
QString askSavePath(QWidget* parent, const QString& current, const QString& folder);
// Where the window suggests writing a file: beside the scene when it lies in a folder of the user's, else the
// user's documents (or home) folder; never the bundled scenes' folder, which an update replaces.
QString workFolder(const QString& scenePath, const QString& bundledFolder);
// "name.json[*] - MetaVol", "untitled[*] - MetaVol" before the scene has a file.
QString windowTitleFor(const QString& path);

} // namespace mv::ui
