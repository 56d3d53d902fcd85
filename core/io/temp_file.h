#pragma once
#include <string>

namespace mv {

// A temporary file beside its target, named .metavol-PID-XXXXXX.NAME: in the target's own folder, so the
// final rename stays on one file system and never goes through $TMPDIR. The PID in the name lets a later run
// tell a temporary left by a killed run (its PID is gone) from one that is being written; creating a new
// temporary removes the dead runs' ones in that folder. The file is removed when this goes, unless
// commit() renamed it over the target.
class TempFile {
public:
    explicit TempFile(const std::string& target);
    ~TempFile();
    TempFile(const TempFile&) = delete;
    TempFile& operator=(const TempFile&) = delete;

    const std::string& path() const { return path_; }
    const std::string& target() const { return target_; }
    // fsyncs the temporary and renames it over the target; throws IoError naming the target.
    void commit();
    // The target's folder (".", not "", for a bare name).
    static std::string folderOf(const std::string& target);

private:
    std::string target_;
    std::string path_;
    bool committed_ = false;
};

// Removes the temporaries of MetaVol runs that are no longer alive in folder; returns how many it removed.
int removeStaleTemporaries(const std::string& folder);

} // namespace mv
