#include "long_call.h"

#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace py = pybind11;

namespace mv::python {

namespace {

constexpr auto kPollInterval = std::chrono::milliseconds(50);

// The share of the predicted work done so far, as the command line's progress bar computes it; 0 while the
// whole is not known.
double shareDone(const WorkMeter& meter)
{
    const double expected = meter.expected(), terms = double(meter.terms());
    return expected > terms && terms > 0 ? terms / expected : 0.0;
}

// A worker's end, as the waiting thread sees it.
struct Completion {
    std::mutex mutex;
    std::condition_variable wake;
    bool done = false;
    std::exception_ptr failure;

    // With the GIL released: true once the worker has finished, false after the poll interval.
    bool waitBriefly()
    {
        py::gil_scoped_release release;
        std::unique_lock lock(mutex);
        return wake.wait_for(lock, kPollInterval, [this] { return done; });
    }
};

} // namespace

WorkMeter callMeter(const CallControl& control)
{
    if (!(control.termBudget > 0))
        throw py::value_error("term_budget: must be > 0");
    const double cap = double(std::numeric_limits<uint64_t>::max());
    return WorkMeter(control.termBudget >= cap ? std::numeric_limits<uint64_t>::max()
                                               : uint64_t(std::ceil(control.termBudget)),
                     "term_budget");
}

void runLongCall(WorkMeter& meter, const CallControl& control, const std::function<void()>& work)
{
    if (control.threads < 0 || control.threads > 1024)
        throw py::value_error("threads: must be between 0 and 1024, got " + std::to_string(control.threads));
    std::unique_ptr<tbb::global_control> limit;
    if (control.threads > 0)
        limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      size_t(control.threads));
    const bool reports = !control.progress.is_none();
    Completion completion;
    std::thread worker([&] {
        std::exception_ptr failure;
        try {
            work();
        } catch (...) {
            failure = std::current_exception();
        }
        const std::lock_guard lock(completion.mutex);
        completion.failure = failure;
        completion.done = true;
        completion.wake.notify_all();
    });
    std::optional<py::error_already_set> stopper; // the Python exception that stopped the call
    while (!completion.waitBriefly()) {
        if (stopper)
            continue;
        try {
            if (PyErr_CheckSignals() != 0)
                throw py::error_already_set();
            if (reports)
                control.progress(shareDone(meter));
        } catch (py::error_already_set& e) {
            stopper.emplace(std::move(e));
            meter.requestStop();
        }
    }
    {
        // A worker that drops the last reference to a NumPy array takes the GIL to do so: never hold it here.
        py::gil_scoped_release release;
        worker.join();
    }
    if (stopper)
        throw std::move(*stopper);
    if (completion.failure)
        std::rethrow_exception(completion.failure);
    if (reports)
        control.progress(1.0);
}

} // namespace mv::python
