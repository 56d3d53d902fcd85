#pragma once
#include <functional>
#include <string>
#include <vector>

namespace mv {

// One file of a set that changes together: its target, and what writes its whole new content into `file`
// (a temporary beside the target, or the target itself when that is a device or a pipe), throwing IoError
// that names the target.
struct FileToWrite {
    std::string target;
    std::function<void(const std::string& file)> write;
};

// A file whose new content is in memory.
FileToWrite fileWithContent(std::string target, std::string content);

// Writes several files so that they change together: every content first goes to a temporary beside its
// target (io/temp_file.h); only when all are written and flushed are they renamed over their targets, and
// if a rename fails, the targets already replaced get their old files back (or are removed when there was
// none). A target that is a device or a pipe is written in place, after the others; when that fails, the
// others are put back too. Throws IoError naming the file that failed.
void writeFilesTogether(const std::vector<FileToWrite>& files);
void writeFilesTogether(const std::vector<std::pair<std::string, std::string>>& files);

} // namespace mv
