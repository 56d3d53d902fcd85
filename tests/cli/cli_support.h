#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace mv::test {

struct RunResult {
    int exitCode = -1; // the process's exit status; 128 + N when it died of signal N
    std::string out;
    std::string err;
};

// Runs build/bin/metavol (METAVOL_EXE, or the environment's METAVOL_TEST_EXE when set) with the arguments, stdin from
// /dev/null, and captures its output.
RunResult runMetavol(const std::vector<std::string>& args);
// The same with NAME=VALUE entries added to the child's environment only (the test's own is left alone).
RunResult runMetavol(const std::vector<std::string>& args, const std::vector<std::string>& environment);

// Whether this build's metavol has the subcommand (mesh and render need the GUI build, for instance).
bool hasSubcommand(const std::string& name);

// A bundled scene of data/, by file name.
inline std::string data(const std::string& name)
{
    return std::string(METAVOL_DATA_DIR) + "/" + name;
}

// Skips a test of `metavol mesh` in a build without the mesh module.
#define REQUIRE_MESH()                                                                                                 \
    if (!hasSubcommand("mesh"))                                                                                        \
    GTEST_SKIP() << "this metavol has no mesh module"

// A fresh directory under the system's temporary directory, removed with everything in it at the end.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    std::string write(const std::string& name, const std::string& content) const;
    // Names of the entries in the directory, sorted: a partial or temporary output shows up here.
    std::vector<std::string> entries() const;

private:
    std::filesystem::path path_;
};

// A small valid scene (two overlapping Murakami balls, 10 frames, ball 1 tracked) as JSON text.
std::string validSceneJson();

// Replaces every "{KEY}" in text with value.
std::string substitute(std::string text, const std::string& key, const std::string& value);

} // namespace mv::test
