#include "ui/frame_job.h"

#include "ui/number_format.h"

#include <QEventLoop>
#include <QProgressDialog>
#include <QTimer>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

namespace mv::ui {

namespace {

constexpr int kQuietMs = 500;    // frames that take less never show the dialog
constexpr int kProgressMs = 200; // how often the dialog's text is renewed

const char* stageName(FrameWork::Stage stage)
{
    switch (stage) {
    case FrameWork::Stage::Graph: return "the metaball graph";
    case FrameWork::Stage::Picture: return "the octree picture";
    case FrameWork::Stage::Volume: return "the volume";
    case FrameWork::Stage::Surface: return "the isosurface";
    }
    return "";
}

} // namespace

void FrameJob::waitWithProgress(QEventLoop& loop, FrameWork& work, int frame, const std::function<bool()>& done)
{
    QProgressDialog dialog(parent_);
    dialog.setWindowTitle("Computing the frame");
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setRange(0, 0);
    dialog.setCancelButtonText("Cancel");
    dialog.setMinimumDuration(0);
    const auto update = [&] {
        dialog.setLabelText(QString("Frame %1: %2, %3 kernel terms summed")
                                .arg(frame)
                                .arg(stageName(work.stage.load()))
                                .arg(human(double(work.terms()))));
    };
    update();
    QTimer ticker;
    QObject::connect(&ticker, &QTimer::timeout, &dialog, update);
    QObject::connect(&dialog, &QProgressDialog::canceled, &dialog, [&] { work.requestStop(); });
    ticker.start(kProgressMs);
    dialog.show();
    while (!done())
        loop.exec();
}

FrameSnapshot FrameJob::run(const Scene& scene, int frame, const ViewParameters& parameters,
                            const std::vector<Ball>* balls, bool preview)
{
    if (preview) {
        FrameWork work;
        return computeSnapshot(scene, frame, parameters, balls, &work);
    }
    // The worker reads its own copies: the window may change its scene while events are processed.
    const Scene sceneCopy = scene;
    const ViewParameters parametersCopy = parameters;
    const std::optional<std::vector<Ball>> ballsCopy = balls ? std::optional(*balls) : std::nullopt;
    FrameWork work;
    FrameSnapshot result;
    std::exception_ptr error;
    QEventLoop loop;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false; // guarded by mutex
    running_ = true;
    std::thread worker([&] {
        try {
            result = computeSnapshot(sceneCopy, frame, parametersCopy, ballsCopy ? &*ballsCopy : nullptr, &work);
        } catch (...) {
            error = std::current_exception();
        }
        {
            const std::lock_guard lock(mutex);
            done = true;
        }
        finished.notify_one();
        QMetaObject::invokeMethod(&loop, &QEventLoop::quit, Qt::QueuedConnection);
    });
    // A quick frame is waited for without processing events, as a plain call would be.
    bool quick = false;
    {
        std::unique_lock lock(mutex);
        quick = finished.wait_for(lock, std::chrono::milliseconds(kQuietMs), [&] { return done; });
    }
    if (!quick)
        waitWithProgress(loop, work, frame, [&] {
            const std::lock_guard lock(mutex);
            return done;
        });
    worker.join();
    running_ = false;
    if (error)
        std::rethrow_exception(error);
    return result;
}

} // namespace mv::ui
