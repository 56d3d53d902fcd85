// Where the window suggests writing files: the user's folder, never the bundled scenes'.
#include "ui_test_support.h"

#include "ui/window/scene_file_dialogs.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace mv::ui {
namespace {

QString documentsOrHome()
{
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return !documents.isEmpty() && QFileInfo(documents).isDir() ? documents : QDir::homePath();
}

TEST(WorkFolder, IsTheScenesFolderWhenItIsTheUsers)
{
    QTemporaryDir mine;
    const QString scene = mine.filePath("wave.json");
    EXPECT_EQ(QFileInfo(workFolder(scene, test::dataFile("default.json").section('/', 0, -2))).canonicalFilePath(),
              QFileInfo(mine.path()).canonicalFilePath());
}

TEST(WorkFolder, IsNeverTheBundledScenesFolder)
{
    const QString bundled = QFileInfo(test::dataFile("drops-38.json")).absolutePath();
    const QString suggested = workFolder(test::dataFile("drops-38.json"), bundled);
    EXPECT_NE(QFileInfo(suggested).canonicalFilePath(), QFileInfo(bundled).canonicalFilePath());
    EXPECT_EQ(suggested, documentsOrHome());
}

TEST(WorkFolder, IsTheUsersDocumentsForAnUntitledScene)
{
    EXPECT_EQ(workFolder(QString(), QString()), documentsOrHome());
}

} // namespace
} // namespace mv::ui
