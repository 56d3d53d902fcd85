#include "io/file_set.h"

#include "error.h"
#include "io/atomic_file.h"
#include "io/temp_file.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

namespace mv {

namespace {

bool isRegularOrAbsent(const std::string& path, bool& exists)
{
    struct stat st {};
    exists = ::stat(path.c_str(), &st) == 0;
    return !exists || S_ISREG(st.st_mode);
}

void writeTo(const std::string& file, const std::string& target, const std::string& content)
{
    const int fd = ::open(file.c_str(), O_WRONLY | O_TRUNC);
    bool ok = fd >= 0;
    for (size_t done = 0; ok && done < content.size();) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        ok = n > 0;
        done += ok ? size_t(n) : 0;
    }
    const int err = errno;
    if (fd >= 0 && ::close(fd) != 0 && ok)
        throw IoError("cannot write " + target + ": " + std::strerror(errno));
    if (!ok)
        throw IoError("cannot write " + target + ": " + std::strerror(err));
}

// One regular target: its new content's temporary and, when it existed, a second name for its old file.
struct Staged {
    std::unique_ptr<TempFile> fresh;
    std::unique_ptr<TempFile> old; // a hard link to the target as it was
    bool existed = false;
    bool replaced = false;
};

// Without hard links (some file systems have none) the old file cannot be put back; the set is then only as
// safe as its renames, which fail only when the folder itself goes away.
void keepOld(Staged& s)
{
    s.old = std::make_unique<TempFile>(s.fresh->target());
    ::unlink(s.old->path().c_str());
    if (::link(s.fresh->target().c_str(), s.old->path().c_str()) != 0)
        s.old.reset();
}

void putBack(std::vector<Staged>& staged)
{
    for (Staged& s : staged) {
        if (!s.replaced)
            continue;
        if (s.existed && s.old)
            ::rename(s.old->path().c_str(), s.fresh->target().c_str());
        else if (!s.existed)
            ::unlink(s.fresh->target().c_str());
    }
}

} // namespace

FileToWrite fileWithContent(std::string target, std::string content)
{
    FileToWrite f;
    f.target = target;
    f.write = [target, content = std::move(content)](const std::string& file) {
        if (file == target)
            writeFileAtomically(target, content);
        else
            writeTo(file, target, content);
    };
    return f;
}

void writeFilesTogether(const std::vector<FileToWrite>& files)
{
    std::vector<Staged> staged;
    std::vector<const FileToWrite*> inPlace;
    for (const FileToWrite& file : files) {
        bool exists = false;
        if (!isRegularOrAbsent(file.target, exists)) {
            inPlace.push_back(&file);
            continue;
        }
        Staged s;
        s.existed = exists;
        s.fresh = std::make_unique<TempFile>(file.target);
        file.write(s.fresh->path());
        if (exists)
            keepOld(s);
        staged.push_back(std::move(s));
    }
    try {
        for (Staged& s : staged) {
            s.fresh->commit();
            s.replaced = true;
        }
        for (const FileToWrite* file : inPlace)
            file->write(file->target);
    } catch (...) {
        putBack(staged);
        throw;
    }
}

void writeFilesTogether(const std::vector<std::pair<std::string, std::string>>& files)
{
    std::vector<FileToWrite> set;
    set.reserve(files.size());
    for (const auto& [target, content] : files)
        set.push_back(fileWithContent(target, content));
    writeFilesTogether(set);
}

} // namespace mv
