#include "ui/series_worker.h"

#include <QMetaObject>
#include <QPointer>
#include <QThread>

namespace mv::ui {

SeriesWorker::SeriesWorker(QObject* parent) : QObject(parent)
{
}

SeriesWorker::~SeriesWorker()
{
    cancel();
    wait();
}

void SeriesWorker::start(const Scene& scene, const PreserveOptions& options)
{
    cancel();
    wait();
    auto cancelFlag = std::make_shared<std::atomic<bool>>(false);
    cancel_ = cancelFlag;
    const int generation = ++generation_;
    QPointer<SeriesWorker> self(this);
    thread_ = QThread::create([scene, options, cancelFlag, generation, self] {
        // Results go back through the owner's event loop; a stale run's are dropped there.
        auto post = [&](auto fn) {
            if (self)
                QMetaObject::invokeMethod(
                    self.data(),
                    [self, generation, fn] {
                        if (self && self->generation_ == generation)
                            fn(self.data());
                    },
                    Qt::QueuedConnection);
        };
        try {
            auto series = std::make_shared<FrameSeries>();
            series->options = options;
            PreserveOptions none = series->options;
            none.mode = PreserveMode::None;
            PreservingAnimation preserved(scene, series->options);
            PreservingAnimation unpreserved(scene, none);
            const int total = preserved.frames();
            for (int f = 0; f < total; ++f) {
                if (cancelFlag->load()) {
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
        } catch (const std::exception& e) {
            const QString message = QString::fromStdString(e.what());
            post([message](SeriesWorker* w) { emit w->failed(message); });
        }
    });
    thread_->start();
}

void SeriesWorker::cancel()
{
    if (cancel_)
        cancel_->store(true);
}

bool SeriesWorker::running() const
{
    return thread_ && thread_->isRunning();
}

void SeriesWorker::wait()
{
    if (thread_) {
        thread_->wait();
        delete thread_;
        thread_ = nullptr;
    }
}

} // namespace mv::ui
