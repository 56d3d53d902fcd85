#include "ui/frame/volume_worker.h"

#include "error.h"
#include "field/field.h"
#include "field/kernel.h"
#include "volume/error_control.h"
#include "wall_clock.h"
#include "work_meter.h"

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

VolumeWorker::VolumeWorker(QObject* parent) : QObject(parent), run_(this)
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
    run_.start([balls = std::move(balls), kernel, threshold, options, relError,
                meter](const WorkerRun<VolumeWorker>::Post& post) mutable {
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
}

void VolumeWorker::cancel()
{
    if (meter_)
        meter_->requestStop();
    run_.drop(); // what the stopped run posted before it saw the stop is dropped too
}

bool VolumeWorker::running() const
{
    return run_.running();
}

void VolumeWorker::wait()
{
    run_.wait();
}

} // namespace mv::ui
