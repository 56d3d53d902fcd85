#pragma once
#include <string>
#include <utility>
#include <vector>

namespace mv {

// Writes several files so that they change together: every content first goes to a temporary beside its
// target (io/temp_file.h); only when all are written and flushed are they renamed over their targets, and
// if a rename fails, the targets already replaced get their old files back (or are removed when there was
// none). A target that is a device or a pipe is written in place, after the others. Throws IoError naming
// the file that failed.
void writeFilesTogether(const std::vector<std::pair<std::string, std::string>>& files);

} // namespace mv
