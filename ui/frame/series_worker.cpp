#include "ui/frame/series_worker.h"

#include "error.h"

namespace mv::ui {

SeriesWorker::SeriesWorker(QObject* parent) : QObject(parent), run_(this)
{
}

SeriesWorker::~SeriesWorker()
{
    cancel();
    wait();
}

void SeriesWorker::start(const Scene& scene, const PreserveOptions& options, uint64_t termBudget)
{
    cancel();
    wait();
    // The run's work budget, as the command line's (--term-budget): a scene too costly to animate, such as
    // thousands of coincident balls, fails with the budget's message instead of running for hours. Cancelling
    // asks the meter to stop, which ends the frame in progress too.
    auto meter = std::make_shared<WorkMeter>(termBudget, "metavol animate --term-budget");
    meter_ = meter;
    // Results go back through the owner's event loop; a stale run's are dropped there.
    run_.start([scene, options, meter](const WorkerRun<SeriesWorker>::Post& post) {
        try {
            auto series = std::make_shared<FrameSeries>();
            series->options = options;
            series->options.meter = meter.get();
            PreserveOptions none = series->options;
            none.mode = PreserveMode::None;
            PreservingAnimation preserved(scene, series->options);
            PreservingAnimation unpreserved(scene, none);
            const int total = preserved.frames();
            for (int f = 0; f < total; ++f) {
                if (meter->stopRequested()) {
                    post([](SeriesWorker* w) { emit w->cancelled(); });
                    return;
                }
                series->preserved.push_back(preserved.next());
                series->unpreserved.push_back(unpreserved.next());
                if (f == 0)
                    series->leafEdge = preserved.leafEdge();
                post([f, total](SeriesWorker* w) { emit w->progress(f + 1, total); });
            }
            std::shared_ptr<const FrameSeries> done = series;
            post([done](SeriesWorker* w) { emit w->finished(done); });
        } catch (const Interrupted&) {
            post([](SeriesWorker* w) { emit w->cancelled(); });
        } catch (const std::exception& e) {
            const QString message = QString::fromStdString(e.what());
            post([message](SeriesWorker* w) { emit w->failed(message); });
        }
    });
}

void SeriesWorker::cancel()
{
    if (!meter_ || meter_->stopRequested())
        return;
    meter_->requestStop();
    run_.drop(); // what the stopped run posted before it saw the stop is dropped: it says so here instead
    if (running())
        emit cancelled();
}

bool SeriesWorker::running() const
{
    return run_.running();
}

void SeriesWorker::wait()
{
    run_.wait();
}

} // namespace mv::ui
