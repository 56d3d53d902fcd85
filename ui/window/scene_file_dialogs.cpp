#include "ui/window/scene_file_dialogs.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>

namespace mv::ui {

UnsavedAnswer askAboutUnsavedChanges(QWidget* parent)
{
    const auto answer =
        QMessageBox::warning(parent, "MetaVol", "The scene has unsaved changes. Save them?",
                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return UnsavedAnswer::Save;
    return answer == QMessageBox::Discard ? UnsavedAnswer::Discard : UnsavedAnswer::Cancel;
}

QString askOpenPath(QWidget* parent, const QString& current)
{
    const QString dir = current.isEmpty() ? QString() : QFileInfo(current).absolutePath();
    return QFileDialog::getOpenFileName(parent, "Open scene", dir, "MetaVol scenes (*.json);;All files (*)");
}

QString askSavePath(QWidget* parent, const QString& current)
{
    return QFileDialog::getSaveFileName(parent, "Save scene", current.isEmpty() ? "scene.json" : current,
                                        "MetaVol scenes (*.json)");
}

QString windowTitleFor(const QString& path)
{
    const QString name = path.isEmpty() ? QString("untitled") : QFileInfo(path).fileName();
    return name + "[*] - MetaVol";
}

} // namespace mv::ui
