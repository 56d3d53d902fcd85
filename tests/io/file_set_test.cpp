// Outputs that change together (io/file_set.h): every target gets its new content, or none does.
#include "error.h"
#include "io/file_set.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace mv {
namespace {

namespace fs = std::filesystem;

std::string contentOf(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct Folder {
    fs::path path = fs::temp_directory_path() / ("metavol-file-set-" + std::to_string(::getpid()));
    Folder() { fs::create_directories(path); }
    ~Folder() { fs::remove_all(path); }
    // Every entry's name, temporaries included.
    size_t entries() const { return size_t(std::distance(fs::directory_iterator(path), fs::directory_iterator())); }
};

TEST(FileSet, WritesEveryTargetWithItsContent)
{
    Folder dir;
    const std::string a = (dir.path / "a.csv").string(), b = (dir.path / "b.json").string();
    std::ofstream(a) << "old";
    writeFilesTogether({{a, "first"}, {b, "second"}});
    EXPECT_EQ(contentOf(a), "first");
    EXPECT_EQ(contentOf(b), "second");
    EXPECT_EQ(dir.entries(), 2u); // no temporary left beside them
}

TEST(FileSet, AWriterThatFailsLeavesEveryTargetAsItWas)
{
    Folder dir;
    const std::string kept = (dir.path / "kept.vtp").string(), fresh = (dir.path / "fresh.json").string();
    std::ofstream(kept) << "old mesh";
    FileToWrite failing;
    failing.target = fresh;
    failing.write = [&](const std::string& file) {
        std::ofstream(file) << "half";
        throw IoError("cannot write " + fresh + ": the disk is full");
    };
    EXPECT_THROW(writeFilesTogether({fileWithContent(kept, "new mesh"), failing}), IoError);
    EXPECT_EQ(contentOf(kept), "old mesh");
    EXPECT_FALSE(fs::exists(fresh));
    EXPECT_EQ(dir.entries(), 1u);
}

TEST(FileSet, AWriterGetsATemporaryBesideItsTarget)
{
    Folder dir;
    const std::string target = (dir.path / "mesh.ply").string();
    std::string written;
    FileToWrite f;
    f.target = target;
    f.write = [&](const std::string& file) {
        written = file;
        std::ofstream(file) << "bytes";
    };
    writeFilesTogether({f});
    EXPECT_NE(written, target);
    EXPECT_EQ(fs::path(written).parent_path(), dir.path);
    EXPECT_EQ(contentOf(target), "bytes");
}

} // namespace
} // namespace mv
