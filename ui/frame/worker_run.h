#pragma once
#include <QMetaObject>
#include <QPointer>
#include <QThread>

#include <functional>

namespace mv::ui {

// A worker object's one run at a time in a thread of its own, and the generation that tells the newest run's
// results from a stale one's. Results travel back through the owner's event loop and are dropped there when a
// newer run began, the run was dropped, or the owner is gone.
template <class Owner>
class WorkerRun {
public:
    // Hands fn to the owner's thread, where it runs with the owner if this run is still the newest.
    using Post = std::function<void(std::function<void(Owner*)>)>;

    explicit WorkerRun(Owner* owner) : owner_(owner) {}
    ~WorkerRun() { wait(); }
    WorkerRun(const WorkerRun&) = delete;
    WorkerRun& operator=(const WorkerRun&) = delete;

    // Waits for the run before, then runs body(post) as the newest run.
    void start(std::function<void(const Post&)> body)
    {
        wait();
        const int generation = ++generation_;
        QPointer<Owner> self(owner_);
        WorkerRun* run = this; // a member of the owner: alive while self is
        thread_ = QThread::create([body = std::move(body), self, run, generation] {
            const Post post = [self, run, generation](std::function<void(Owner*)> fn) {
                if (self)
                    QMetaObject::invokeMethod(
                        self.data(),
                        [self, run, generation, fn] {
                            if (self && run->generation_ == generation)
                                fn(self.data());
                        },
                        Qt::QueuedConnection);
            };
            body(post);
        });
        thread_->start();
    }
    // What the run in progress posts from now on is dropped.
    void drop() { ++generation_; }
    bool running() const { return thread_ && thread_->isRunning(); }
    // Blocks until the run in progress ends.
    void wait()
    {
        if (thread_) {
            thread_->wait();
            delete thread_;
            thread_ = nullptr;
        }
    }

private:
    Owner* owner_;
    QThread* thread_ = nullptr;
    int generation_ = 0;
};

} // namespace mv::ui
