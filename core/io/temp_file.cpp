#include "io/temp_file.h"

#include "error.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace mv {

namespace {

constexpr const char* kPrefix = ".metavol-";

// The PID in a name of the temporaries' pattern, or 0 when the name does not follow it.
pid_t pidOfTemporary(const std::string& name)
{
    const size_t prefix = std::strlen(kPrefix);
    if (name.compare(0, prefix, kPrefix) != 0)
        return 0;
    const char* digits = name.c_str() + prefix;
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    return end != digits && *end == '-' && std::strlen(end) > 8 && end[7] == '.' && pid > 0 ? pid_t(pid) : 0;
}

bool alive(pid_t pid)
{
    return ::kill(pid, 0) == 0 || errno != ESRCH;
}

} // namespace

std::string TempFile::folderOf(const std::string& target)
{
    const std::filesystem::path dir = std::filesystem::path(target).parent_path();
    return dir.empty() ? "." : dir.string();
}

int removeStaleTemporaries(const std::string& folder)
{
    DIR* dir = ::opendir(folder.c_str());
    if (!dir)
        return 0;
    int removed = 0;
    while (const dirent* entry = ::readdir(dir)) {
        const std::string name = entry->d_name;
        const pid_t pid = pidOfTemporary(name);
        if (pid == 0 || alive(pid))
            continue;
        struct stat st {};
        std::string path = folder;
        path += '/';
        path += name;
        if (::lstat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && st.st_uid == ::geteuid() &&
            ::unlink(path.c_str()) == 0)
            ++removed;
    }
    ::closedir(dir);
    return removed;
}

TempFile::TempFile(const std::string& target) : target_(target)
{
    const std::string folder = folderOf(target);
    removeStaleTemporaries(folder);
    // The target's name comes last, so the temporary keeps its ending: VTK's PLY writer appends ".ply" to
    // a name without it.
    const std::string name = "." + std::filesystem::path(target).filename().string();
    std::string tmpl = folder + "/" + kPrefix + std::to_string(::getpid()) + "-XXXXXX" + name;
    const int fd = ::mkstemps(tmpl.data(), int(name.size()));
    if (fd < 0)
        throw IoError("cannot write " + target + ": " + std::strerror(errno));
    ::fchmod(fd, 0644);
    ::close(fd);
    path_ = tmpl;
}

TempFile::~TempFile()
{
    if (!committed_)
        ::unlink(path_.c_str());
}

void TempFile::commit()
{
    const int fd = ::open(path_.c_str(), O_RDONLY);
    if (fd < 0 || ::fsync(fd) != 0) {
        const int err = errno;
        if (fd >= 0)
            ::close(fd);
        throw IoError("cannot write " + target_ + ": " + std::strerror(err));
    }
    ::close(fd);
    if (::rename(path_.c_str(), target_.c_str()) != 0)
        throw IoError("cannot write " + target_ + ": " + std::strerror(errno));
    committed_ = true;
}

} // namespace mv
