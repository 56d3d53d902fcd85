#include "job_progress.h"

#include "number_text.h"
#include "wall_clock.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace mv::app {

namespace {

constexpr auto kQuietStart = std::chrono::seconds(2);
constexpr auto kTerminalPeriod = std::chrono::milliseconds(200);
constexpr auto kLogPeriod = std::chrono::seconds(5);
constexpr int kBarWidth = 30;

} // namespace

JobProgress::JobProgress(const WorkMeter& meter, std::string label, bool quiet)
    : meter_(meter), label_(std::move(label)), terminal_(::isatty(STDERR_FILENO) == 1)
{
    if (!quiet)
        thread_ = std::thread([this] { run(); });
}

JobProgress::~JobProgress()
{
    if (!thread_.joinable())
        return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        done_ = true;
    }
    wake_.notify_all();
    thread_.join();
    if (drawn_ && terminal_)
        std::fputs("\r\033[K", stderr);
}

std::string JobProgress::line(double seconds) const
{
    const double terms = double(meter_.terms());
    const double expected = meter_.expected();
    std::string text =
        "metavol " + label_ + ": " + human(std::round(seconds)) + " s, " + human(terms) + " kernel terms";
    if (expected > terms && terms > 0) {
        const double share = terms / expected;
        const double left = seconds * (1 - share) / share;
        if (terminal_) {
            const int filled = int(share * kBarWidth);
            text = "metavol " + label_ + " [" + std::string(size_t(filled), '#') +
                   std::string(size_t(kBarWidth - filled), ' ') + "] " + human(std::round(100 * share)) + " %, ETA " +
                   human(std::round(left)) + " s";
        } else {
            text += " (" + human(std::round(100 * share)) + " % of the predicted work, about " +
                    human(std::round(left)) + " s left)";
        }
    }
    return text;
}

void JobProgress::run()
{
    const Clock::time_point start = Clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    if (wake_.wait_until(lock, start + kQuietStart, [this] { return done_; }))
        return;
    for (;;) {
        const double seconds = secondsSince(start);
        if (terminal_)
            std::fprintf(stderr, "\r\033[K%s", line(seconds).c_str());
        else
            std::fprintf(stderr, "%s\n", line(seconds).c_str());
        std::fflush(stderr);
        drawn_ = true;
        if (wake_.wait_for(lock, terminal_ ? kTerminalPeriod : kLogPeriod, [this] { return done_; }))
            return;
    }
}

} // namespace mv::app
