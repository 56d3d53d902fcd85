#include "ui/window/main_window.h"

#include "ui/frame/series_worker.h"
#include "ui/window/frame_status.h"

#include <QTimer>

#include <algorithm>
#include <utility>

namespace mv::ui {

bool MainWindow::VolumeInputs::operator==(const VolumeInputs& o) const
{
    const auto sameBall = [](const Ball& a, const Ball& b) {
        return a.center == b.center && a.radius == b.radius && a.density == b.density && a.axis == b.axis;
    };
    return kernel == o.kernel && threshold == o.threshold && criterion == o.criterion && relError == o.relError &&
           std::equal(balls.begin(), balls.end(), o.balls.begin(), o.balls.end(), sameBall);
}

void MainWindow::certifyVolume()
{
    VolumeInputs inputs{snapshot_.balls, scene_.kernel, scene_.threshold, parameters_.subdivision.criterion,
                        parameters_.relError};
    if (lastCertified_ && lastCertified_->first == inputs) {
        stopVolume();
        volume_ = lastCertified_->second;
        status_->showVolume(volume_);
        return;
    }
    if (volumeInputs_ && *volumeInputs_ == inputs) {
        status_->showVolume(volume_);
        return;
    }
    volume_ = CertifiedVolume{};
    status_->volumeStarted(parameters_.relError);
    SubdivisionOptions options;
    options.criterion = inputs.criterion;
    volumeWorker_->start(inputs.balls, inputs.kernel, inputs.threshold, options, inputs.relError);
    volumeInputs_ = std::move(inputs);
}

void MainWindow::stopVolume()
{
    volumeWorker_->cancel();
    volumeInputs_.reset();
    if (std::exchange(seriesAfterVolume_, false))
        startSeries();
}

bool MainWindow::backgroundWorkRunning() const
{
    return volumeInputs_.has_value() || worker_->running() || seriesAfterVolume_ || seriesTimer_->isActive();
}

} // namespace mv::ui
