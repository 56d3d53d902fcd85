#pragma once
#include <exception>
#include <functional>
#include <string>

namespace mv::app {

// Writes the --csv and --params tables together: both new, or both left as they were (io/file_set.h).
// An empty path is skipped.
void writeAnimationTables(const std::string& csvPath, const std::string& setsCsv, const std::string& paramsPath,
                          const std::string& ballsCsv);

// While alive, a run that unwinds with an exception says on stderr which files it left behind (the text
// comes from leftBehind), so a stopped export is never mistaken for a finished one.
class StoppedRunReport {
public:
    explicit StoppedRunReport(std::function<std::string()> leftBehind);
    ~StoppedRunReport();
    StoppedRunReport(const StoppedRunReport&) = delete;
    StoppedRunReport& operator=(const StoppedRunReport&) = delete;

private:
    std::function<std::string()> leftBehind_;
    int exceptionsAtStart_;
};

} // namespace mv::app
