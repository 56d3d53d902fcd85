#pragma once
#include <QObject>
#include <QStringList>

class QMenu;

namespace mv::ui {

// File > Open Recent: the last scenes opened or saved, kept in the user's settings.
class RecentFiles : public QObject {
    Q_OBJECT
public:
    RecentFiles(QMenu* menu, QObject* parent);

    // Puts the file first; nothing is written while read-only.
    void add(const QString& path);
    // A batch run reads the list but must not add the scenes a script screenshots to it.
    void setReadOnly(bool readOnly) { readOnly_ = readOnly; }
    QStringList files() const;

signals:
    void openRequested(const QString& path);

private:
    void rebuildMenu();

    QMenu* menu_;
    bool readOnly_ = false;
};

} // namespace mv::ui
