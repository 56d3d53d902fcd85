#include "metered_job.h"

#include "command_common.h"

#include <cmath>
#include <limits>

namespace mv::app {

namespace {

uint64_t wholeTerms(double budget)
{
    return budget >= double(std::numeric_limits<uint64_t>::max()) ? std::numeric_limits<uint64_t>::max()
                                                                  : uint64_t(std::ceil(budget));
}

} // namespace

MeteredJob::MeteredJob(double termBudget, const std::string& label, bool quiet)
    : meter(wholeTerms(termBudget), "--term-budget"), interrupts(meter), progress(meter, label, quiet)
{
}

void addTermBudgetOption(CLI::App& cmd, double& termBudget)
{
    cmd.add_option("--term-budget", termBudget,
                   "refuse or stop a job that would sum more kernel terms than this (one ball's term in one field "
                   "value or bound; about 1e8 per second on 2 cores when cells hold many balls)")
        ->check(positiveNumber())
        ->capture_default_str();
}

} // namespace mv::app
