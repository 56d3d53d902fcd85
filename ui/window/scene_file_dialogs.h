#pragma once
#include <QString>

class QWidget;

namespace mv::ui {

// The questions the window asks around a scene file, each a standard dialog.
enum class UnsavedAnswer { Save, Discard, Cancel };
UnsavedAnswer askAboutUnsavedChanges(QWidget* parent);
// The file to open or to save to, starting beside the current one; empty when the user cancels.
QString askOpenPath(QWidget* parent, const QString& current);
QString askSavePath(QWidget* parent, const QString& current);
// "name.json[*] - MetaVol", "untitled[*] - MetaVol" before the scene has a file.
QString windowTitleFor(const QString& path);

} // namespace mv::ui
