#pragma once
#include "interrupt_guard.h"
#include "job_progress.h"
#include "work_meter.h"

#include <CLI/CLI.hpp>

#include <string>

namespace mv::app {

// A CLI job under its work budget (--term-budget), stopped cleanly by Ctrl+C, with progress on stderr.
// Members are built in order: the meter first, so the guard and the progress may refer to it.
struct MeteredJob {
    MeteredJob(double termBudget, const std::string& label, bool quiet);

    WorkMeter meter;
    InterruptGuard interrupts;
    JobProgress progress;
};

// --term-budget N for a subcommand; the value is kept as a double so that 2e10 may be typed.
void addTermBudgetOption(CLI::App& cmd, double& termBudget);

} // namespace mv::app
