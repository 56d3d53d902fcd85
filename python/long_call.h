#pragma once
#include "work_meter.h"

#include <pybind11/pybind11.h>

#include <functional>

namespace mv::python {

// What every long call takes besides its own arguments.
struct CallControl {
    pybind11::object progress; // None, or a callable given the share done, 0 to 1
    int threads = 0;           // worker threads; 0: all cores (the numbers do not depend on it)
    double termBudget = 5e9;   // kernel terms the call may sum, as the command line's --term-budget
};

// Runs work on a worker thread while the calling thread, with the GIL released, waits. Every 50 ms it takes
// the GIL back for a moment to run Python's signal handlers (Ctrl+C) and the progress callback. A
// KeyboardInterrupt, or an exception raised by the callback, asks the meter to stop: the engine unwinds at
// its next check, and the Python exception propagates. The worker never touches a Python object.
void runLongCall(WorkMeter& meter, const CallControl& control, const std::function<void()>& work);

// The call's meter: control.termBudget, named "term_budget" in messages.
WorkMeter callMeter(const CallControl& control);

} // namespace mv::python
