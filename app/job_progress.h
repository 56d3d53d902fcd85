#pragma once
#include "work_meter.h"

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace mv::app {

// Progress of a long job on stderr, from its meter: nothing for the first 2 s, then on a terminal a bar with
// the share done and an ETA (redrawn 5 times a second), elsewhere a line every 5 s. The share and the ETA come
// from the meter's expected terms; without them the terms so far are shown. Silent when quiet.
class JobProgress {
public:
    JobProgress(const WorkMeter& meter, std::string label, bool quiet);
    ~JobProgress(); // stops the reports and clears the bar
    JobProgress(const JobProgress&) = delete;
    JobProgress& operator=(const JobProgress&) = delete;

private:
    void run();
    std::string line(double seconds) const;

    const WorkMeter& meter_;
    std::string label_;
    bool terminal_ = false;
    bool drawn_ = false;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool done_ = false;
    std::thread thread_;
};

} // namespace mv::app
