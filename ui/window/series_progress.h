#pragma once
#include <QWidget>

class QProgressBar;
class QStatusBar;

namespace mv::ui {

class SeriesWorker;

// The preserved frames being computed, in the status bar: frames done of all, and a Cancel button. Shown
// while the worker runs.
class SeriesProgress : public QWidget {
    Q_OBJECT
public:
    SeriesProgress(SeriesWorker* worker, QStatusBar* bar);

    // A run of this many frames started.
    void started(int frames);

private:
    void stopped();

    QProgressBar* bar_;
};

} // namespace mv::ui
