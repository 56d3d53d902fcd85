#include "io/atomic_file.h"

#include "error.h"
#include "io/temp_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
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
    TempFile tmp(path);
    const int fd = ::open(tmp.path().c_str(), O_WRONLY | O_TRUNC);
    if (fd < 0)
        failWrite(path, errno);
    writeAll(fd, content, path);
    if (::close(fd) != 0)
        failWrite(path, errno);
    tmp.commit();
}

std::string readWholeFile(const std::string& path, uint64_t maxBytes, const std::string& what)
{
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        throw InputError(path + ": cannot open: " + std::strerror(errno));
    if (S_ISDIR(st.st_mode))
        throw InputError(path + ": cannot open: it is a directory");
    const auto tooLarge = [&](const std::string& size) {
        return InputError(path + ": " + size + "; " + what + " may have at most " + std::to_string(maxBytes) +
                          " bytes (" + std::to_string(maxBytes >> 20) + " MiB)");
    };
    if (S_ISREG(st.st_mode) && uint64_t(st.st_size) > maxBytes)
        throw tooLarge("the file has " + std::to_string(st.st_size) + " bytes");
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0)
        throw InputError(path + ": cannot open: " + std::strerror(errno));
    // Read in chunks up to one byte past the limit, whatever the file is: a device or a pipe has no size to
    // check first, and /dev/zero never ends.
    std::string text;
    char chunk[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0) {
            const int err = errno;
            ::close(fd);
            throw InputError(path + ": cannot read: " + std::strerror(err));
        }
        if (n == 0)
            break;
        if (text.size() + size_t(n) > maxBytes) {
            ::close(fd);
            throw tooLarge(std::string(S_ISREG(st.st_mode) ? "the file" : "the stream") + " goes on past " +
                           std::to_string(maxBytes) + " bytes");
        }
        text.append(chunk, size_t(n));
    }
    ::close(fd);
    return text;
}

std::string readWholeFile(const std::string& path)
{
    return readWholeFile(path, kDefaultReadLimit, "a file");
}

} // namespace mv
