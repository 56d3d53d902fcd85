#pragma once
#include <QString>

class QMainWindow;

namespace mv::ui {

// Errors shown at the window's edge: the status bar always, a message box unless quiet (tests, batch runs).
// The last one is kept either way, so that a caller without a box can still say what went wrong.
class ErrorReport {
public:
    explicit ErrorReport(QMainWindow& window) : window_(window) {}

    void report(const QString& title, const QString& text);
    void setQuiet(bool quiet) { quiet_ = quiet; }
    bool quiet() const { return quiet_; }
    const QString& last() const { return last_; }

private:
    QMainWindow& window_;
    bool quiet_ = false;
    QString last_;
};

} // namespace mv::ui
