#include "interrupt_guard.h"

#include <atomic>
#include <csignal>

namespace mv::app {

namespace {

std::atomic<WorkMeter*> guarded{nullptr};
struct sigaction previousInt {
}, previousTerm{};

extern "C" void askToStop(int signal)
{
    // Only lock-free atomic stores here, which a signal handler may make.
    if (WorkMeter* meter = guarded.load())
        meter->requestStop();
    // The next signal of this kind takes its default action: a job that does not check in time can still be ended.
    std::signal(signal, SIG_DFL);
}

} // namespace

InterruptGuard::InterruptGuard(WorkMeter& meter)
{
    guarded.store(&meter);
    struct sigaction action {};
    action.sa_handler = askToStop;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previousInt);
    sigaction(SIGTERM, &action, &previousTerm);
}

InterruptGuard::~InterruptGuard()
{
    sigaction(SIGINT, &previousInt, nullptr);
    sigaction(SIGTERM, &previousTerm, nullptr);
    guarded.store(nullptr);
}

} // namespace mv::app
