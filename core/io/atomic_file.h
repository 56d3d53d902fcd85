#pragma once
#include <cstdint>
#include <string>

namespace mv {

// Writes content to path so that a reader sees either the old file or the whole new one:
// a temporary file beside it (io/temp_file.h), flushed, then renamed over it. A path that names something other
// than a regular file (a device such as /dev/full, a pipe) is written in place, since renaming over it
// would replace the device. Throws IoError naming the path and the reason; leaves no temporary behind.
void writeFileAtomically(const std::string& path, const std::string& content);

// Largest file readWholeFile(path) reads.
constexpr uint64_t kDefaultReadLimit = 256ull << 20;

// Reads a whole file, of any kind (regular, device, pipe, FIFO), but never more than maxBytes: past them it
// throws InputError naming the path, the limit and what was read ("a scene file"). Also InputError when the
// file cannot be opened or read.
std::string readWholeFile(const std::string& path, uint64_t maxBytes, const std::string& what);
std::string readWholeFile(const std::string& path);

} // namespace mv
