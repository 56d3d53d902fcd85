#include "ui/frame/frame_job.h"

#include "ui/frame/compute_snapshot.h"
#include "ui/frame/frame_budget.h"
#include "ui/frame/number_format.h"
#include "ui/frame/view_parameters.h"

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

const char* stageName(FrameBudget::Stage stage)
{
    switch (stage) {
    case FrameBudget::Stage::Graph: return "the metaball graph";
    case FrameBudget::Stage::Picture: return "the octree picture";
    case FrameBudget::Stage::Volume: return "the volume";
    case FrameBudget::Stage::Surface: return "the isosurface";
    }
    return "";
}

} // namespace

void FrameJob::waitWithProgress(QEventLoop& loop, FrameBudget& budget, int frame, const std::function<bool()>& done)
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
                                .arg(stageName(budget.stage.load()))
                                .arg(humanText(double(budget.terms()))));
    };
    update();
    QTimer ticker;
    QObject::connect(&ticker, &QTimer::timeout, &dialog, update);
    QObject::connect(&dialog, &QProgressDialog::canceled, &dialog, [&] { budget.requestStop(); });
    ticker.start(kProgressMs);
    dialog.show();
    while (!done())
        loop.exec();
}

FrameSnapshot FrameJob::run(const Scene& scene, int frame, const ViewParameters& parameters,
                            const std::vector<Ball>* balls, bool preview)
{
    if (preview) {
        FrameBudget budget;
        return computeSnapshot(scene, frame, parameters, balls, &budget);
    }
    // The worker reads its own copies: the window may change its scene while events are processed.
    const Scene sceneCopy = scene;
    const ViewParameters parametersCopy = parameters;
    const std::optional<std::vector<Ball>> ballsCopy = balls ? std::optional(*balls) : std::nullopt;
    FrameBudget budget;
    FrameSnapshot result;
    std::exception_ptr error;
    QEventLoop loop;
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false; // guarded by mutex
    running_ = true;
    std::thread worker([&] {
        try {
            result = computeSnapshot(sceneCopy, frame, parametersCopy, ballsCopy ? &*ballsCopy : nullptr, &budget);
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
        waitWithProgress(loop, budget, frame, [&] {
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
