#include "io/atomic_file.h"

#include "error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace mv {

namespace {

[[noreturn]] void failWrite(const std::string& path, int err)
{
    throw IoError("cannot write " + path + ": " + std::strerror(err));
}

void writeAll(int fd, const std::string& content, const std::string& path)
{
    const char* p = content.data();
    size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            const int err = errno;
            ::close(fd);
            throw IoError("cannot write " + path + ": " + std::strerror(err));
        }
        p += n;
        left -= size_t(n);
    }
}

void writeInPlace(const std::string& path, const std::string& content)
{
    const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC);
    if (fd < 0)
        failWrite(path, errno);
    writeAll(fd, content, path);
    if (::close(fd) != 0)
        failWrite(path, errno);
}

} // namespace

void writeFileAtomically(const std::string& path, const std::string& content)
{
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        if (S_ISDIR(st.st_mode))
            throw IoError("cannot write " + path + ": it is a directory");
        writeInPlace(path, content);
        return;
    }
    std::filesystem::path target(path);
    std::filesystem::path dir = target.parent_path();
    if (dir.empty())
        dir = ".";
    std::string tmpl = (dir / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0)
        failWrite(path, errno);
    try {
        writeAll(fd, content, path);
        if (::fsync(fd) != 0) {
            const int err = errno;
            ::close(fd);
            failWrite(path, err);
        }
        if (::close(fd) != 0)
            failWrite(path, errno);
        ::chmod(tmpl.c_str(), 0644);
        if (::rename(tmpl.c_str(), path.c_str()) != 0)
            failWrite(path, errno);
    } catch (...) {
        ::unlink(tmpl.c_str());
        throw;
    }
}

std::string readWholeFile(const std::string& path)
{
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw InputError(path + ": cannot open: " + std::strerror(errno));
    if (S_ISDIR(st.st_mode))
        throw InputError(path + ": cannot open: it is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError(path + ": cannot open: " + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad())
        throw InputError(path + ": cannot read");
    return ss.str();
}

} // namespace mv
