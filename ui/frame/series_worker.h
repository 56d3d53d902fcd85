#pragma once
#include "preserve/animation.h"
#include "scene/scene.h"
#include "ui/frame/worker_run.h"
#include "work_meter.h"

#include <QObject>

#include <memory>
#include <vector>

namespace mv::ui {

// The animation's frames, with the scene's preservation and without it (mode none): the timeline shows the
// first, the volume plot both.
struct FrameSeries {
    std::vector<FrameResult> preserved;
    std::vector<FrameResult> unpreserved;
    PreserveOptions options;
    double leafEdge = 0; // the lattice the preserved run chose at frame 0, reused by edits
};

// Computes a FrameSeries in a worker thread, frame by frame, so that the window never waits; a new start
// cancels the run in progress. Signals arrive in the owner's thread.
class SeriesWorker : public QObject {
    Q_OBJECT
public:
    explicit SeriesWorker(QObject* parent = nullptr);
    ~SeriesWorker() override;

    // Runs the scene with these options, and with mode none for comparison, within termBudget kernel terms
    // for both (past it, failed() says so, naming the budget).
    void start(const Scene& scene, const PreserveOptions& options, uint64_t termBudget = kDefaultTermBudget);
    // Stops the run in progress: nothing more of it arrives but cancelled(), at once.
    void cancel();
    bool running() const;
    // Blocks until the run in progress ends (tests, shutdown).
    void wait();

signals:
    void progress(int done, int total);
    void finished(std::shared_ptr<const mv::ui::FrameSeries> series);
    void failed(const QString& message);
    void cancelled();

private:
    std::shared_ptr<WorkMeter> meter_; // the run in progress's; its stop request is the cancel
    WorkerRun<SeriesWorker> run_;
};

} // namespace mv::ui
