#include "ui/window/error_report.h"

#include <QMainWindow>
#include <QMessageBox>
#include <QStatusBar>

namespace mv::ui {

void ErrorReport::report(const QString& title, const QString& text)
{
    last_ = text;
    window_.statusBar()->showMessage(title + ": " + text, 10000);
    if (!quiet_)
        QMessageBox::warning(&window_, title, text);
}

} // namespace mv::ui
