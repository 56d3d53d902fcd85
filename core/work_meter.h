#pragma once
#include <atomic>
#include <cstdint>
#include <string>

namespace mv {

// Default ceiling on the kernel terms one job may sum: sized for under a minute on 2 cores where terms
// dominate the cost (10,000 coincident balls with the certified leaf, every cell summing every ball). Where
// cells dominate (a few balls per cell) the cell budget is the one that binds.
constexpr uint64_t kDefaultTermBudget = 5'000'000'000;

// The real cost of a job, counted as it is done: kernel terms summed (one ball's contribution to one field
// value or bound). Cells undercount it when every cell holds every ball. One meter is shared by every thread
// and every pass of a job; the job's stop request (Ctrl+C, a window closing) travels with it, so a long loop
// checks one thing. Without a meter (nullptr in the options) a job is unmetered.
class WorkMeter {
public:
    // option: what the user types to raise the budget, named in messages ("--term-budget").
    explicit WorkMeter(uint64_t termBudget = kDefaultTermBudget, std::string option = "--term-budget");
    // A meter for a prediction's probe: what is left of the job's budget, and the job's stop request. Its terms
    // are not the job's until added, so a probe that passes the budget gives a figure instead of a stop.
    explicit WorkMeter(const WorkMeter& job, int probeTag);

    // Adds terms; false once the job must stop (budget passed or stop requested). Thread-safe, lock-free.
    bool add(uint64_t terms);
    // Throws what stopped the job: BudgetExhausted past the budget, Interrupted after requestStop(). No-op
    // otherwise.
    void throwIfStopped() const;
    // Refuses up front (BudgetRefused) a job predicted to sum `predicted` more terms than are left; `what`
    // names the job ("depth 7 of the subdivision").
    void refuseIfPredictedOver(double predicted, const std::string& what) const;

    void requestStop() { stopRequested_.store(true, std::memory_order_relaxed); }
    bool stopped() const;
    bool stopRequested() const;
    uint64_t terms() const { return terms_.load(std::memory_order_relaxed); }
    uint64_t budget() const { return budget_; }
    const std::string& option() const { return option_; }

    // The whole job's predicted terms (0 when unknown), for a progress bar's fraction and ETA.
    void setExpected(double terms) { expected_.store(terms, std::memory_order_relaxed); }
    double expected() const { return expected_.load(std::memory_order_relaxed); }

private:
    uint64_t budget_;
    std::string option_;
    const WorkMeter* job_ = nullptr; // a probe's job, whose stop request it shares
    std::atomic<uint64_t> terms_{0};
    std::atomic<bool> stopRequested_{false};
    std::atomic<double> expected_{0};
};

} // namespace mv
