#include "animate_outputs.h"

#include "io/file_set.h"

#include <iostream>
#include <utility>
#include <vector>

namespace mv::app {

void writeAnimationTables(const std::string& csvPath, const std::string& setsCsv, const std::string& paramsPath,
                          const std::string& ballsCsv)
{
    std::vector<std::pair<std::string, std::string>> files;
    if (!csvPath.empty())
        files.emplace_back(csvPath, setsCsv);
    if (!paramsPath.empty())
        files.emplace_back(paramsPath, ballsCsv);
    writeFilesTogether(files);
}

StoppedRunReport::StoppedRunReport(std::function<std::string()> leftBehind)
    : leftBehind_(std::move(leftBehind)), exceptionsAtStart_(std::uncaught_exceptions())
{
}

StoppedRunReport::~StoppedRunReport()
{
    if (std::uncaught_exceptions() <= exceptionsAtStart_ || !leftBehind_)
        return;
    const std::string left = leftBehind_();
    if (!left.empty())
        std::cerr << "metavol animate: the run stopped; it left " << left << "\n";
}

} // namespace mv::app
