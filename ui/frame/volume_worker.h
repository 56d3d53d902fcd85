#pragma once
#include "scene/scene.h"
#include "ui/frame/worker_run.h"
#include "volume/octree_volume.h"

#include <QObject>

#include <memory>
#include <string>
#include <vector>

namespace mv {
class WorkMeter;
}

namespace mv::ui {

// The volume the window reports for the frame shown: certified bounds refined until their relative half
// width is at most the window's target, as `metavol volume --certified --rel-error` does. Each pass on the
// way is reported too, so the bounds narrow on screen while the last passes run.
struct CertifiedVolume {
    double volume = 0; // the bounds' midpoint
    double lower = 0;
    double upper = 0;
    double relError = 0;    // the target: (upper - lower) / 2 <= relError * lower once certified
    int depth = 0;          // the last pass's
    double seconds = 0;     // since the work began
    bool done = false;      // false: a pass on the way; true: the last one
    bool certified = false; // done, and the bounds met the target
    std::string stopReason; // done but not certified: why (the budget, the deepest level)

    // (upper - lower) / 2 / lower, the figure the target bounds; 0 for an empty liquid
    double halfWidth() const { return lower > 0 ? 0.5 * (upper - lower) / lower : 0; }
};

// One certified measurement of the balls shown, the window's only source of its V. It runs in a worker
// thread so the frame is drawn at once and the bounds follow; a new start, or cancel(), stops the one in
// progress, and only the newest start's reports arrive, in the owner's thread.
class VolumeWorker : public QObject {
    Q_OBJECT
public:
    explicit VolumeWorker(QObject* parent = nullptr);
    ~VolumeWorker() override;

    // options: the window's criterion (depth, leaf rule and placement are error control's).
    void start(std::vector<Ball> balls, const std::string& kernel, double threshold, SubdivisionOptions options,
               double relError);
    // Stops the measurement in progress; nothing more of it arrives.
    void cancel();
    bool running() const;
    // Blocks until the measurement in progress ends (tests, shutdown); its reports still arrive after.
    void wait();

signals:
    void refined(const mv::ui::CertifiedVolume& volume);
    void failed(const QString& message);

private:
    std::shared_ptr<WorkMeter> meter_; // the run in progress's; its stop request is the cancel
    WorkerRun<VolumeWorker> run_;
};

} // namespace mv::ui
