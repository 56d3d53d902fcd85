#include "ui/window/recent_files.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace mv::ui {

namespace {
constexpr int kMaxRecent = 8;
constexpr const char* kKey = "recentFiles";
} // namespace

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu)
{
    rebuildMenu();
}

QStringList RecentFiles::files() const
{
    return QSettings().value(kKey).toStringList();
}

void RecentFiles::add(const QString& path)
{
    if (readOnly_)
        return;
    QStringList list = files();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    list.removeAll(absolute);
    list.prepend(absolute);
    while (list.size() > kMaxRecent)
        list.removeLast();
    QSettings().setValue(kKey, list);
    rebuildMenu();
}

void RecentFiles::rebuildMenu()
{
    menu_->clear();
    const QStringList list = files();
    for (const QString& f : list)
        menu_->addAction(QFileInfo(f).fileName() + "   " + f, this, [this, f] { emit openRequested(f); });
    menu_->setEnabled(!list.isEmpty());
}

} // namespace mv::ui
