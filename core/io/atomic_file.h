#pragma once
#include <string>

namespace mv {

// Writes content to path so that a reader sees either the old file or the whole new one:
// a temporary file beside it, flushed, then renamed over it. A path that names something other
// than a regular file (a device such as /dev/full, a pipe) is written in place, since renaming over it
// would replace the device. Throws IoError naming the path and the reason; leaves no temporary behind.
void writeFileAtomically(const std::string& path, const std::string& content);

// Reads a whole file; throws InputError naming the path when it cannot.
std::string readWholeFile(const std::string& path);

} // namespace mv
