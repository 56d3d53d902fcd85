#include "work_meter.h"

#include "error.h"
#include "number_text.h"

#include <cmath>

namespace mv {

namespace {

// A figure to type after the option: whole terms, 20 % above the need, so a rerun does not stop just short.
std::string raisedBudget(double need)
{
    return std::to_string(uint64_t(std::ceil(1.2 * need)));
}

} // namespace

WorkMeter::WorkMeter(uint64_t termBudget, std::string option) : budget_(termBudget), option_(std::move(option))
{
}

WorkMeter::WorkMeter(const WorkMeter& job, int)
    : budget_(job.terms() < job.budget() ? job.budget() - job.terms() : 0), option_(job.option()), job_(&job)
{
}

bool WorkMeter::add(uint64_t terms)
{
    const uint64_t now = terms_.fetch_add(terms, std::memory_order_relaxed) + terms;
    return now <= budget_ && !stopRequested();
}

bool WorkMeter::stopRequested() const
{
    return stopRequested_.load(std::memory_order_relaxed) || (job_ && job_->stopRequested());
}

bool WorkMeter::stopped() const
{
    return terms() > budget_ || stopRequested();
}

void WorkMeter::throwIfStopped() const
{
    if (stopRequested())
        throw Interrupted("stopped on request after " + human(double(terms())) + " kernel terms; nothing was written");
    if (terms() > budget_) {
        const double need = expected();
        throw BudgetExhausted("stopped after " + human(double(terms())) +
                              " kernel terms summed, past the work budget of " + human(double(budget_)) + " (" +
                              option_ + ")" + (need > double(budget_) ? "; the job needs about " + human(need) : "") +
                              "; raise " + option_ + (need > double(budget_) ? " to " + raisedBudget(need) : "") +
                              " or ask for less work; nothing was written");
    }
}

void WorkMeter::refuseIfPredictedOver(double predicted, const std::string& what) const
{
    const double total = double(terms()) + predicted;
    if (total > double(budget_))
        throw BudgetRefused(what + " would sum about " + human(predicted) + " kernel terms, past the work budget of " +
                            human(double(budget_)) + " (" + option_ + "); raise " + option_ + " to at least " +
                            raisedBudget(total) + " or ask for less work; nothing was written");
}

} // namespace mv
