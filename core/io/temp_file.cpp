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

constexpr const char* kMarker = ".metavol-";
constexpr const char* kSuffix = ".tmp";

// The PID in a name of the temporaries' pattern, or 0 when the name does not follow it.
pid_t pidOfTemporary(const std::string& name)
{
    const size_t marker = name.rfind(kMarker);
    const size_t suffix = std::strlen(kSuffix);
    if (name.empty() || name[0] != '.' || marker == std::string::npos || name.size() < suffix ||
        name.compare(name.size() - suffix, suffix, kSuffix) != 0)
        return 0;
    const char* digits = name.c_str() + marker + std::strlen(kMarker);
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    return end != digits && *end == '-' && pid > 0 ? pid_t(pid) : 0;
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
        const std::string path = folder + "/" + name;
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
    std::string name = std::filesystem::path(target).filename().string();
    std::string tmpl = folder + "/." + name + kMarker + std::to_string(::getpid()) + "-XXXXXX" + kSuffix;
    const int fd = ::mkstemps(tmpl.data(), int(std::strlen(kSuffix)));
    if (fd < 0)
        throw IoError("cannot write " + target + ": cannot create a temporary file in " + folder + ": " +
                      std::strerror(errno));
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
