#include "ui/window/scene_file_dialogs.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QStandardPaths>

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

QString askSavePath(QWidget* parent, const QString& current, const QString& folder)
{
    const QString name = current.isEmpty() ? QString("scene.json") : QFileInfo(current).fileName();
    return QFileDialog::getSaveFileName(parent, "Save scene", QDir(folder).filePath(name), "MetaVol scenes (*.json)");
}

QString workFolder(const QString& scenePath, const QString& bundledFolder)
{
    if (!scenePath.isEmpty()) {
        const QFileInfo folder(QFileInfo(scenePath).absolutePath());
        const bool bundled =
            !bundledFolder.isEmpty() && folder.canonicalFilePath() == QFileInfo(bundledFolder).canonicalFilePath();
        if (!bundled && folder.isDir() && folder.isWritable())
            return folder.absoluteFilePath();
    }
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return !documents.isEmpty() && QFileInfo(documents).isDir() ? documents : QDir::homePath();
}

QString windowTitleFor(const QString& path)
{
    const QString name = path.isEmpty() ? QString("untitled") : QFileInfo(path).fileName();
    return name + "[*] - MetaVol";
}

} // namespace mv::ui
