#include "ui/window/series_progress.h"

#include "ui/frame/series_worker.h"

#include <QHBoxLayout>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>

#include <algorithm>

namespace mv::ui {

SeriesProgress::SeriesProgress(SeriesWorker* worker, QStatusBar* bar) : QWidget(bar), bar_(new QProgressBar(this))
{
    setObjectName("seriesProgress");
    bar_->setMaximumWidth(180);
    bar_->setFormat("frames %v / %m");
    auto* cancel = new QToolButton(this);
    cancel->setText("Cancel");
    cancel->setToolTip("Stop computing the preserved frames");
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    row->addWidget(bar_);
    row->addWidget(cancel);
    bar->addPermanentWidget(this);
    hide();
    connect(cancel, &QToolButton::clicked, this, [worker, bar] {
        worker->cancel();
        bar->showMessage("Preservation cancelled: frames show the keyframed balls", 6000);
    });
    connect(worker, &SeriesWorker::progress, this, [this](int done, int total) {
        bar_->setRange(0, total);
        bar_->setValue(done);
    });
    connect(worker, &SeriesWorker::finished, this, &SeriesProgress::stopped);
    connect(worker, &SeriesWorker::failed, this, &SeriesProgress::stopped);
    connect(worker, &SeriesWorker::cancelled, this, &SeriesProgress::stopped);
}

void SeriesProgress::started(int frames)
{
    bar_->setRange(0, std::max(1, frames));
    bar_->setValue(0);
    show();
}

void SeriesProgress::stopped()
{
    hide();
}

} // namespace mv::ui
