#pragma once
#include "work_meter.h"

namespace mv::app {

// While alive, Ctrl+C (SIGINT) and SIGTERM ask the meter's job to stop: the job unwinds at its next check,
// removes its temporary files and writes nothing. A second Ctrl+C ends the process at once, as usual.
class InterruptGuard {
public:
    explicit InterruptGuard(WorkMeter& meter);
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};

} // namespace mv::app
