// Bounded work and clean failure: budgets on kernel terms and edges, bounded reads of devices and
// FIFOs, atomic writes beside the target (never through $TMPDIR), stale temporaries removed, multi-file outputs
// whole or absent, Ctrl+C, and meshes at the extremes of the documented magnitudes.
#include "cli/cli_support.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace mv::test {
namespace {

// n Murakami balls of radius R at the origin: every cell of a subdivision holds every ball.
std::string coincidentScene(int n, double radius = 1.0, double threshold = 0.25)
{
    std::ostringstream s;
    s.precision(17);
    s << R"({"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": )" << threshold
      << R"(, "balls": [)";
    for (int i = 0; i < n; ++i)
        s << (i ? ", " : "") << R"({"center": [0, 0, 0], "radius": )" << radius << R"(, "density": 1})";
    s << "]}\n";
    return s.str();
}

std::string slurp(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A PID that no process has any more: a child that has exited and been reaped.
pid_t deadPid()
{
    const pid_t pid = ::fork();
    if (pid == 0)
        ::_exit(0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
}

// 1000 balls at one point: the first depth of error control alone passes a budget of 1e6 terms and is refused
// before it runs; under 1e8 the first depth runs and refinement stops before the next, unconverged and saying so.
TEST(Budget, CoincidentBallsAreRefusedOrStoppedAtTheTermBudgetNamingIt)
{
    TempDir dir;
    const std::string scene = dir.write("coincident.json", coincidentScene(1000));
    RunResult r = runMetavol({"volume", scene, "--term-budget", "1e6", "--threads", "2"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("the first depth (5) would sum about"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("raise --term-budget to at least"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    r = runMetavol({"volume", scene, "--term-budget", "1e8", "--threads", "2", "--json"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("kernel terms, past the work budget of 1e+08 (--term-budget"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("\"converged\": false"), std::string::npos);
}

TEST(Budget, AFixedPassPredictedPastTheTermBudgetIsRefusedWithTheFigure)
{
    TempDir dir;
    const std::string scene = dir.write("coincident.json", coincidentScene(200));
    const RunResult r = runMetavol({"volume", scene, "--depth", "10", "--term-budget", "1e9"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("this subdivision would sum about"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("raise --term-budget to at least"), std::string::npos) << r.err;
}

TEST(Budget, MeshRefusesAnExtractionPastTheTermBudgetBeforeWriting)
{
    REQUIRE_MESH();
    TempDir dir;
    const std::string scene = dir.write("coincident.json", coincidentScene(1000));
    const RunResult r = runMetavol({"mesh", scene, "--out", dir.file("m.vtp"), "--term-budget", "1e8"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("the extraction on a grid of 128 x 128 x 128 cells would sum about"), std::string::npos)
        << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"coincident.json"});
}

TEST(Budget, GraphOfCoincidentBallsIsRefusedAtTheEdgeBudgetWithTheCount)
{
    TempDir dir;
    const std::string scene = dir.write("coincident.json", coincidentScene(2000));
    RunResult r = runMetavol({"graph", scene, "--edge-budget", "100000"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_NE(r.err.find("the metaball graph has 1999000 edges"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--edge-budget"), std::string::npos) << r.err;
    // Under the default budget (10^7) the same graph is printed.
    r = runMetavol({"graph", scene});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("1999000 edges"), std::string::npos);
}

TEST(BoundedRead, DevZeroIsRefusedAtTheScenesSizeLimit)
{
    const RunResult r = runMetavol({"volume", "/dev/zero"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "metavol: /dev/zero: the stream goes on past 268435456 bytes; a scene file may have at most "
                     "268435456 bytes (256 MiB)\n");
    EXPECT_EQ(r.err.find("line 1"), std::string::npos);
}

// A writer that never stops: the reader must give up at the limit. SIGPIPE is ignored here, so the writer
// sees EPIPE when metavol closes its end.
TEST(BoundedRead, AnEndlessFifoIsRefusedAndAFiniteOneIsRead)
{
    TempDir dir;
    const std::string fifo = dir.file("scene.fifo");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::signal(SIGPIPE, SIG_IGN);
    std::thread endless([&] {
        const int fd = ::open(fifo.c_str(), O_WRONLY);
        const std::string chunk(1 << 16, ' ');
        while (fd >= 0 && ::write(fd, chunk.data(), chunk.size()) > 0) {
        }
        if (fd >= 0)
            ::close(fd);
    });
    RunResult r = runMetavol({"volume", fifo});
    endless.join();
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(fifo + ": the stream goes on past 268435456 bytes"), std::string::npos) << r.err;

    std::thread finite([&] {
        std::ofstream out(fifo);
        out << validSceneJson();
    });
    r = runMetavol({"volume", fifo, "--depth", "4", "--json"});
    finite.join();
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

TEST(AtomicWrite, MeshWritesBesideItsTargetWithoutTmpdir)
{
    REQUIRE_MESH();
    TempDir dir;
    const RunResult r =
        runMetavol({"mesh", data("fig3-five-balls.json"), "--resolution", "24", "--out", dir.file("f.obj"), "--quiet"},
                   {"TMPDIR=/nonexistent"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"f.obj"});
}

// What a run killed while writing leaves (a temporary of MetaVol's pattern with a dead PID) is removed by the
// next run that writes in that folder; a live run's temporary (this test's own PID) is left alone.
TEST(AtomicWrite, ANextRunRemovesTheTemporariesOfKilledRuns)
{
    TempDir dir;
    const std::string stale = ".metavol-" + std::to_string(deadPid()) + "-a1b2c3.f.vtp";
    const std::string live = ".metavol-" + std::to_string(::getpid()) + "-d4e5f6.g.vtp";
    dir.write(stale, std::string(1000, 'x'));
    dir.write(live, "y");
    dir.write("mine.tmp", "z"); // not MetaVol's pattern
    const std::string scene = dir.write("s.json", validSceneJson());
    const RunResult r = runMetavol({"animate", scene, "--frames", "2", "--csv", dir.file("sets.csv"), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{live, "mine.tmp", "s.json", "sets.csv"}));
}

// kill -9 during a mesh run, timed without polling: as soon as the run prints its first progress line (after
// 2 s of work) it is killed. The next run in the folder must leave exactly its own file.
TEST(AtomicWrite, AKilledMeshFollowedByACleanRunLeavesNoStrayFile)
{
    REQUIRE_MESH();
    TempDir dir;
    int err[2];
    ASSERT_EQ(::pipe(err), 0);
    const std::string out = dir.file("m.vtp");
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(err[1], 2);
        ::close(err[0]);
        const std::string exe = METAVOL_EXE, scene = data("blob-1000.json");
        ::execl(exe.c_str(), exe.c_str(), "mesh", scene.c_str(), "--resolution", "400", "--out", out.c_str(),
                "--threads", "1", static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(err[1]);
    char c = 0;
    const ssize_t got = ::read(err[0], &c, 1); // blocks until the first progress line (after 2 s) or exit
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ::close(err[0]);
    EXPECT_EQ(got, 1) << "the run printed no progress before it ended";
    const RunResult r =
        runMetavol({"mesh", data("fig3-five-balls.json"), "--resolution", "24", "--out", out, "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.vtp"});
}

TEST(MultiFile, CsvAndParamsChangeTogetherOrNotAtAll)
{
    TempDir dir;
    const std::string scene = dir.write("s.json", validSceneJson());
    const std::string csv = dir.write("sets.csv", "old sets\n");
    RunResult r = runMetavol({"animate", scene, "--frames", "2", "--csv", csv, "--params", dir.file("no/such/b.csv")});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(slurp(csv), "old sets\n") << "one table replaced, the other not";
    const std::string params = dir.write("balls.csv", "old balls\n");
    r = runMetavol({"animate", scene, "--frames", "2", "--csv", csv, "--params", params, "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(slurp(csv), "old sets\n");
    EXPECT_NE(slurp(params), "old balls\n");
}

// A disk that fills during an export (RLIMIT_FSIZE with SIGXFSZ ignored: a write past the size fails with
// EFBIG, as on a full disk). An earlier complete series in the folder must not survive to look finished, and
// the message says what the run left.
TEST(MultiFile, AnExportStoppedByAFullDiskLeavesNoFinishedLookingSeries)
{
    REQUIRE_MESH();
    TempDir dir;
    const std::string folder = dir.file("out");
    RunResult r = runMetavol(
        {"animate", data("fig6b.json"), "--frames", "2", "--export", folder, "--export-resolution", "16", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(std::filesystem::exists(folder + "/metavol.pvd"));
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    ::getrlimit(RLIMIT_FSIZE, &old);
    rlimit small = old;
    small.rlim_cur = 20000; // a frame's scene fits, its 64-cell mesh does not
    ::setrlimit(RLIMIT_FSIZE, &small);
    r = runMetavol(
        {"animate", data("fig6b.json"), "--frames", "3", "--export", folder, "--export-resolution", "64", "--quiet"});
    ::setrlimit(RLIMIT_FSIZE, &old);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(folder + "/metavol.pvd"));
    EXPECT_FALSE(std::filesystem::exists(folder + "/volumes.csv"));
    EXPECT_NE(r.err.find("the run stopped; it left"), std::string::npos) << r.err;
    for (const auto& e : std::filesystem::directory_iterator(folder))
        EXPECT_NE(e.path().filename().string().rfind(".metavol-", 0), 0u) << e.path();
}

TEST(Interrupt, CtrlCStopsCleanlyWithNoOutput)
{
    TempDir dir;
    const std::string scene = dir.write("coincident.json", coincidentScene(1000));
    int err[2];
    ASSERT_EQ(::pipe(err), 0);
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(err[1], 2);
        ::close(err[0]);
        const std::string exe = METAVOL_EXE;
        ::execl(exe.c_str(), exe.c_str(), "animate", scene.c_str(), "--frames", "3", "--csv",
                (dir.path() / "sets.csv").c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    ::close(err[1]);
    char c = 0;
    ASSERT_EQ(::read(err[0], &c, 1), 1); // the first progress line: the job is under way
    ::kill(pid, SIGINT);
    std::string rest(1, c);
    char buf[4096];
    for (ssize_t n; (n = ::read(err[0], buf, sizeof buf)) > 0;)
        rest.append(buf, size_t(n));
    ::close(err[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 130) << rest;
    EXPECT_NE(rest.find("metavol: stopped on request"), std::string::npos) << rest;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"coincident.json"});
}

TEST(Extremes, MeshesAtTheDocumentedMagnitudesWorkOrSayHowToScale)
{
    REQUIRE_MESH();
    TempDir dir;
    // T0 = 1e-90: the surface lies on the influence spheres themselves.
    std::string scene = dir.write("t0.json", coincidentScene(1, 1.0, 1e-90));
    RunResult r = runMetavol({"mesh", scene, "--resolution", "32", "--out", dir.file("t0.vtp"), "--json", "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"closed\": true"), std::string::npos);
    // R = 1e30 fits single precision and is meshed; R = 1e100 and 1e-100 are refused with the way out.
    scene = dir.write("big.json", coincidentScene(2, 1e30));
    r = runMetavol({"mesh", scene, "--resolution", "32", "--out", dir.file("big.vtp"), "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    for (const char* radius : {"1e100", "1e-100"}) {
        scene = dir.write("x.json", coincidentScene(2, std::atof(radius)));
        r = runMetavol({"mesh", scene, "--resolution", "32", "--out", dir.file("x.vtp")});
        EXPECT_EQ(r.exitCode, 2) << radius << ": " << r.err;
        EXPECT_NE(r.err.find("scale the scene"), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(dir.file("x.vtp")));
    }
}

} // namespace
} // namespace mv::test
