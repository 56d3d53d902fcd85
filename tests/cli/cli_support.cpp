#include "cli/cli_support.h"

#include <algorithm>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace mv::test {

namespace {

std::string slurp(const std::filesystem::path& p)
{
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace

RunResult runMetavol(const std::vector<std::string>& args)
{
    return runMetavol(args, {});
}

RunResult runMetavol(const std::vector<std::string>& args, const std::vector<std::string>& environment)
{
    // The captures live outside any test's directory, so that they never count as an output left behind.
    TempDir capture;
    const std::string outPath = capture.file("stdout"), errPath = capture.file("stderr");
    // METAVOL_TEST_EXE runs the tests against another build's executable (a GUI build's, with mesh and render).
    const char* exe = std::getenv("METAVOL_TEST_EXE");
    std::vector<std::string> argvStore = {exe && *exe ? exe : METAVOL_EXE};
    argvStore.insert(argvStore.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argvStore)
        argv.push_back(a.data());
    argv.push_back(nullptr);

    const pid_t pid = ::fork();
    if (pid < 0)
        throw std::runtime_error("fork failed");
    if (pid == 0) {
        const int in = ::open("/dev/null", O_RDONLY);
        const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (in < 0 || out < 0 || err < 0)
            ::_exit(127);
        ::dup2(in, 0);
        ::dup2(out, 1);
        ::dup2(err, 2);
        for (const std::string& entry : environment)
            ::putenv(const_cast<char*>(entry.c_str()));
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
    }
    RunResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(outPath);
    r.err = slurp(errPath);
    return r;
}

bool hasSubcommand(const std::string& name)
{
    const RunResult r = runMetavol({name, "--help"});
    return r.exitCode == 0;
}

TempDir::TempDir()
{
    std::string tmpl = (std::filesystem::temp_directory_path() / "metavol-test-XXXXXX").string();
    if (!::mkdtemp(tmpl.data()))
        throw std::runtime_error("cannot create a temporary directory");
    path_ = tmpl;
}

TempDir::~TempDir()
{
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& content) const
{
    const std::string p = file(name);
    std::ofstream out(p, std::ios::binary);
    out << content;
    if (!out)
        throw std::runtime_error("cannot write " + p);
    return p;
}

std::vector<std::string> TempDir::entries() const
{
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string validSceneJson()
{
    return R"({
  "format": "metavol-scene",
  "version": 1,
  "name": "two balls",
  "kernel": "murakami",
  "threshold": 0.25,
  "balls": [
    {"center": [0, 0, 0], "radius": 1.0, "density": 1.0},
    {"center": [1.2, 0, 0], "radius": 1.0, "density": 1.0}
  ],
  "animation": {
    "frames": 10,
    "tracks": [{"ball": 1, "keys": [{"frame": 0, "center": [1.2, 0, 0]}, {"frame": 9, "center": [2.5, 0, 0]}]}]
  },
  "preserve": {"mode": "global", "coefficients": [4, 4, 2, 1], "tolerance": 1e-3}
}
)";
}

std::string substitute(std::string text, const std::string& key, const std::string& value)
{
    const std::string pattern = "{" + key + "}";
    for (size_t at = text.find(pattern); at != std::string::npos; at = text.find(pattern, at + value.size()))
        text.replace(at, pattern.size(), value);
    return text;
}

} // namespace mv::test
