#include "ui/frame/volume_worker.h"

#include "error.h"
#include "field/field.h"
#include "field/kernel.h"
#include "volume/error_control.h"
#include "wall_clock.h"
#include "work_meter.h"

#include <QMetaObject>
#include <QPointer>
#include <QThread>

namespace mv::ui {

namespace {

CertifiedVolume fromEstimate(const DepthEstimate& e, int depth, double relError, double seconds)
{
    CertifiedVolume v;
    v.volume = e.volume;
    v.lower = e.lower;
    v.upper = e.upper;
    v.relError = relError;
    v.depth = depth;
    v.seconds = seconds;
    return v;
}

} // namespace

VolumeWorker::VolumeWorker(QObject* parent) : QObject(parent)
{
}

VolumeWorker::~VolumeWorker()
{
    cancel();
    wait();
}

void VolumeWorker::start(std::vector<Ball> balls, const std::string& kernel, double threshold,
                         SubdivisionOptions options, double relError)
{
    cancel();
    wait();
    // The command line's budget: a frame too costly to certify stops with its message instead of running for
    // hours, and the window says so.
    auto meter = std::make_shared<WorkMeter>(kDefaultTermBudget, "metavol volume --term-budget");
    meter_ = meter;
    const int generation = ++generation_;
    QPointer<VolumeWorker> self(this);
    thread_ = QThread::create(
        [balls = std::move(balls), kernel, threshold, options, relError, meter, generation, self]() mutable {
            const auto post = [&](auto fn) {
                if (self)
                    QMetaObject::invokeMethod(
                        self.data(),
                        [self, generation, fn] {
                            if (self && self->generation_ == generation)
                                fn(self.data());
                        },
                        Qt::QueuedConnection);
            };
            const auto start = Clock::now();
            try {
                if (balls.empty()) {
                    CertifiedVolume empty;
                    empty.relError = relError;
                    empty.done = empty.certified = true;
                    post([empty](VolumeWorker* w) { emit w->refined(empty); });
                    return;
                }
                const Field field(balls, kernelByName(kernel), threshold);
                options.meter = meter.get();
                ErrorControlOptions control;
                control.relError = relError;
                control.certified = true;
                const ControlledVolume c =
                    refineToRelativeError(field, options, control, [&](const VolumeResult& r, const DepthEstimate& e) {
                        const CertifiedVolume pass = fromEstimate(e, r.depth, relError, secondsSince(start));
                        post([pass](VolumeWorker* w) { emit w->refined(pass); });
                    });
                CertifiedVolume last = fromEstimate(c.estimate, c.result.depth, relError, secondsSince(start));
                last.done = true;
                last.certified = c.certified;
                last.stopReason = c.stopReason;
                post([last](VolumeWorker* w) { emit w->refined(last); });
            } catch (const Interrupted&) {
                // a newer start or the window closing: nobody waits for this one
            } catch (const std::exception& e) {
                const QString message = QString::fromStdString(e.what());
                post([message](VolumeWorker* w) { emit w->failed(message); });
            }
        });
    thread_->start();
}

void VolumeWorker::cancel()
{
    if (meter_)
        meter_->requestStop();
    ++generation_; // what the stopped run posted before it saw the stop is dropped too
}

bool VolumeWorker::running() const
{
    return thread_ && thread_->isRunning();
}

void VolumeWorker::wait()
{
    if (thread_) {
        thread_->wait();
        delete thread_;
        thread_ = nullptr;
    }
}

} // namespace mv::ui
