// The bad-input table: every untrusted input the command line may meet, with the exact message it
// must give on stderr, its exit code (2 bad input, 1 an output that cannot be written, 0 where the input is
// odd but valid), and the promise that nothing is left behind in the scene's directory.
#include "cli/cli_support.h"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace mv::test {
namespace {

const std::string kHelpHint =
    "Run 'metavol --help' for the subcommands, 'metavol SUBCOMMAND --help' for their options.\n";

// The valid scene with one piece of its text replaced (the piece must occur exactly once).
std::string edited(const std::string& from, const std::string& to)
{
    std::string s = validSceneJson();
    const size_t at = s.find(from);
    if (at == std::string::npos || s.find(from, at + 1) != std::string::npos)
        throw std::logic_error("edited: '" + from + "' must occur once in the valid scene");
    return s.replace(at, from.size(), to);
}

struct BadInput {
    const char* name;
    std::function<std::string()> scene; // the scene file's text, written as scene.json
    std::vector<std::string> args;      // {scene} and {dir} are replaced
    int exitCode;
    std::string err;                                // exact stderr; {scene} is replaced
    std::string outContains = {};                   // a piece stdout must hold, when not empty
    const char* subcommand = nullptr;               // skipped in builds without it (mesh needs the GUI build's VTK)
    std::function<void(const TempDir&)> setup = {}; // makes what the case needs beside the scene
};

// An output name that leads to /dev/full: a mesh's name must end in its format, so /dev/full itself won't do.
std::function<void(const TempDir&)> linkToDevFull(const std::string& name)
{
    return [name](const TempDir& dir) { std::filesystem::create_symlink("/dev/full", dir.file(name)); };
}

std::string valid()
{
    return validSceneJson();
}

std::string repeated(const std::string& piece, int n)
{
    std::string s;
    for (int k = 0; k < n; ++k)
        s += piece;
    return s;
}

// The subcommands this build has, in the order of `metavol --help`, as main() lists them for an unknown one.
std::string subcommands()
{
    std::istringstream help(runMetavol({"--help"}).out);
    std::string line, list;
    bool inList = false;
    while (std::getline(help, line)) {
        if (line.rfind("Subcommands:", 0) == 0) {
            inList = true;
        } else if (inList && line.size() > 2 && line[0] == ' ' && line[2] != ' ') {
            const std::string name = line.substr(2, line.find(' ', 2) - 2);
            list += (list.empty() ? "" : ", ") + name;
        }
    }
    return list;
}

// Exact match, except that {N} stands for one number (a predicted cell count that the engine's probes set).
bool matchesMessage(const std::string& actual, const std::string& expected)
{
    const size_t at = expected.find("{N}");
    if (at == std::string::npos)
        return actual == expected;
    const std::string head = expected.substr(0, at), tail = expected.substr(at + 3);
    if (actual.size() < head.size() + tail.size() + 1 || actual.compare(0, head.size(), head) != 0 ||
        actual.compare(actual.size() - tail.size(), tail.size(), tail) != 0)
        return false;
    const std::string number = actual.substr(head.size(), actual.size() - head.size() - tail.size());
    return number.find_first_not_of("0123456789.e+-") == std::string::npos;
}

const std::vector<std::string> kVolume = {"volume", "{scene}", "--depth", "4", "--json"};

std::vector<BadInput> cases()
{
    return {
        // Malformed JSON: the place as a line and a column.
        {"EmptyFile", [] { return std::string(); }, kVolume, 2,
         "metavol: {scene}: line 1, column 1: malformed JSON: syntax error while parsing value - unexpected end of "
         "input; expected '[', '{', or a literal\n"},
        {"UnclosedObject", [] { return std::string(R"({"format": "metavol-scene", "version": 1)"); }, kVolume, 2,
         "metavol: {scene}: line 1, column 41: malformed JSON: syntax error while parsing object - unexpected end "
         "of input; expected '}'\n"},
        {"TrailingComma",
         [] {
             return edited(R"("density": 1.0}
  ],)",
                           R"("density": 1.0},
  ],)");
         },
         kVolume, 2,
         "metavol: {scene}: line 10, column 3: malformed JSON: syntax error while parsing value - unexpected ']'; "
         "expected '[', '{', or a literal\n"},
        {"TrailingGarbage", [] { return valid() + "}"; }, kVolume, 2,
         "metavol: {scene}: line 17, column 1: malformed JSON: syntax error while parsing value - unexpected '}'; "
         "expected end of input\n"},
        {"NotUtf8", [] { return edited(R"("two balls")", "\"two \xff balls\""); }, kVolume, 2,
         "metavol: {scene}: line 4, column 16: malformed JSON: syntax error while parsing value - invalid string: "
         "ill-formed UTF-8 byte; last read: '\"two \xff'\n"},
        {"TopLevelArray", [] { return std::string("[1, 2, 3]"); }, kVolume, 2,
         "metavol: {scene}: (top level): must be an object, not an array\n"},
        {"DuplicateKey", [] { return edited(R"("threshold": 0.25,)", R"("threshold": 0.25, "threshold": 0.5,)"); },
         kVolume, 2, "metavol: {scene}: threshold: duplicate key\n"},
        {"NestedTooDeep",
         [] {
             return edited(R"("name": "two balls",)",
                           "\"extra\": " + std::string(100, '[') + std::string(100, ']') + ",");
         },
         kVolume, 2, "metavol: {scene}: extra" + repeated("[0]", 63) + ": nested more than 64 levels deep\n"},

        // Wrong types.
        {"ThresholdString", [] { return edited(R"("threshold": 0.25)", R"("threshold": "0.25")"); }, kVolume, 2,
         "metavol: {scene}: threshold: must be a number, not the string \"0.25\"\n"},
        {"BallsObject", [] { return edited(R"("balls": [)", R"("balls": {"a": 1}, "old": [)"); }, kVolume, 2,
         "metavol: {scene}: balls: must be an array, not an object\n"},
        {"CenterTwoNumbers",
         [] { return edited(R"("center": [1.2, 0, 0], "radius")", R"("center": [1.2, 0], "radius")"); }, kVolume, 2,
         "metavol: {scene}: balls[1].center: must be an array of three numbers\n"},
        {"RadiusBoolean", [] { return edited(R"([0, 0, 0], "radius": 1.0)", R"([0, 0, 0], "radius": true)"); }, kVolume,
         2, "metavol: {scene}: balls[0].radius: must be a number, not true\n"},
        {"FrameNotInteger", [] { return edited(R"("frames": 10)", R"("frames": 2.5)"); }, kVolume, 2,
         "metavol: {scene}: animation.frames: must be an integer, got 2.5\n"},
        {"VersionHuge", [] { return edited(R"("version": 1)", R"("version": 18446744073709551615)"); }, kVolume, 2,
         "metavol: {scene}: version: must be an integer, got 18446744073709551615, which is far too large\n"},

        // Missing keys and wrong values of the header.
        {"MissingFormat", [] { return edited(R"("format": "metavol-scene",)", ""); }, kVolume, 2,
         "metavol: {scene}: format: missing required key\n"},
        {"MissingKernel", [] { return edited(R"("kernel": "murakami",)", ""); }, kVolume, 2,
         "metavol: {scene}: kernel: missing required key\n"},
        {"MissingDensity",
         [] {
             return edited(R"("radius": 1.0, "density": 1.0}
  ])",
                           R"("radius": 1.0}
  ])");
         },
         kVolume, 2, "metavol: {scene}: balls[1].density: missing required key\n"},
        {"WrongFormat", [] { return edited(R"("metavol-scene")", R"("metaball-scene")"); }, kVolume, 2,
         "metavol: {scene}: format: must be \"metavol-scene\", got \"metaball-scene\"\n"},
        {"Version4", [] { return edited(R"("version": 1)", R"("version": 4)"); }, kVolume, 2,
         "metavol: {scene}: version: unsupported version 4 (this program reads versions 1, 2 and 3)\n"},
        {"AxisInVersion1",
         [] { return edited(R"([0, 0, 0], "radius": 1.0)", R"([0, 0, 0], "axis": [1, 0, 0], "radius": 1.0)"); },
         kVolume, 2,
         "metavol: {scene}: balls[0].axis: a capsule's axis needs \"version\": 2 (this file says version 1)\n"},
        {"AxisNotANumber",
         [] {
             std::string s = edited(R"([0, 0, 0], "radius": 1.0)", R"([0, 0, 0], "axis": [1, "x", 0], "radius": 1.0)");
             return s.replace(s.find(R"("version": 1)"), 12, R"("version": 2)");
         },
         kVolume, 2, "metavol: {scene}: balls[0].axis[1]: must be a number, not the string \"x\"\n"},
        {"UnknownKernel", [] { return edited(R"("murakami")", R"("gauss")"); }, kVolume, 2,
         "metavol: {scene}: kernel: unknown kernel \"gauss\" (known: murakami, wyvill, nishimura, blender)\n"},

        // NaN and infinity: JSON has neither, so they arrive as overflowing numbers, bare words or strings.
        {"RadiusOverflow", [] { return edited(R"([0, 0, 0], "radius": 1.0)", R"([0, 0, 0], "radius": 1e999)"); },
         kVolume, 2,
         "metavol: {scene}: balls[0].radius: the number 1e999 is out of range (JSON numbers must be finite)\n"},
        {"CenterOverflow", [] { return edited(R"([1.2, 0, 0], "radius")", R"([1.2, -1e999, 0], "radius")"); }, kVolume,
         2, "metavol: {scene}: balls[1].center[1]: the number -1e999 is out of range (JSON numbers must be finite)\n"},
        {"DensityNaNString",
         [] {
             return edited(R"([0, 0, 0], "radius": 1.0, "density": 1.0)",
                           R"([0, 0, 0], "radius": 1.0, "density": "NaN")");
         },
         kVolume, 2,
         "metavol: {scene}: balls[0].density: must be a finite number, not the string \"NaN\" (JSON has no NaN or "
         "Infinity)\n"},
        {"ThresholdInfinityString", [] { return edited(R"("threshold": 0.25)", R"("threshold": "-Infinity")"); },
         kVolume, 2,
         "metavol: {scene}: threshold: must be a finite number, not the string \"-Infinity\" (JSON has no NaN or "
         "Infinity)\n"},
        {"NaNLiteral", [] { return edited(R"("threshold": 0.25)", R"("threshold": NaN)"); }, kVolume, 2,
         "metavol: {scene}: line 6, column 16: malformed JSON: syntax error while parsing value - invalid literal; "
         "last read: '\"threshold\": N' (JSON has no NaN or Infinity)\n"},
        {"InfinityLiteral", [] { return edited(R"([1.2, 0, 0], "radius")", R"([Infinity, 0, 0], "radius")"); }, kVolume,
         2,
         "metavol: {scene}: line 9, column 17: malformed JSON: syntax error while parsing value - invalid literal; "
         "last read: '\"center\": [I' (JSON has no NaN or Infinity)\n"},
        {"RadiusTooLarge", [] { return edited(R"([0, 0, 0], "radius": 1.0)", R"([0, 0, 0], "radius": 1e200)"); },
         kVolume, 2, "metavol: {scene}: balls[0].radius: must be at most 1e+100 in magnitude, got 1e+200\n"},

        // Zero or negative radius, density and T0.
        {"RadiusZero", [] { return edited(R"([0, 0, 0], "radius": 1.0)", R"([0, 0, 0], "radius": 0)"); }, kVolume, 2,
         "metavol: {scene}: balls[0].radius: must be > 0, got 0\n"},
        {"RadiusNegative", [] { return edited(R"([1.2, 0, 0], "radius": 1.0)", R"([1.2, 0, 0], "radius": -1.5)"); },
         kVolume, 2, "metavol: {scene}: balls[1].radius: must be > 0, got -1.5\n"},
        {"RadiusDenormal", [] { return edited(R"([1.2, 0, 0], "radius": 1.0)", R"([1.2, 0, 0], "radius": 1e-310)"); },
         kVolume, 2, "metavol: {scene}: balls[1].radius: must be at least 1e-100, got 1e-310\n"},
        {"DensityZero",
         [] {
             return edited(R"([0, 0, 0], "radius": 1.0, "density": 1.0)",
                           R"([0, 0, 0], "radius": 1.0, "density": 0.0)");
         },
         kVolume, 2, "metavol: {scene}: balls[0].density: must be > 0, got 0.0\n"},
        {"DensityNegative",
         [] {
             return edited(R"([0, 0, 0], "radius": 1.0, "density": 1.0)", R"([0, 0, 0], "radius": 1.0, "density": -2)");
         },
         kVolume, 2,
         "metavol: {scene}: balls[0].density: a negative element needs \"version\": 3 (this file says version 1), got "
         "-2\n"},
        {"ThresholdZero", [] { return edited(R"("threshold": 0.25)", R"("threshold": 0)"); }, kVolume, 2,
         "metavol: {scene}: threshold: must be > 0, got 0\n"},
        {"ThresholdNegative", [] { return edited(R"("threshold": 0.25)", R"("threshold": -0.25)"); }, kVolume, 2,
         "metavol: {scene}: threshold: must be > 0, got -0.25\n"},

        // T0 above the field's maximum: valid, the liquid is empty, and the program says so.
        {"ThresholdAboveMaximumJson", [] { return edited(R"("threshold": 0.25)", R"("threshold": 5)"); }, kVolume, 0,
         "", R"("volume": 0.0)"},
        {"ThresholdAboveMaximumText",
         [] { return edited(R"("threshold": 0.25)", R"("threshold": 5)"); },
         {"volume", "{scene}", "--depth", "4"},
         0,
         "",
         "the liquid is empty: F <= 0 everywhere (T0 = 5 is above the field's maximum)\n"},

        // Tracks.
        {"TrackBallOutOfRange", [] { return edited(R"({"ball": 1,)", R"({"ball": 2,)"); }, kVolume, 2,
         "metavol: {scene}: animation.tracks[0].ball: ball 2 is out of range (the scene has 2 balls)\n"},
        {"TrackBallNegative", [] { return edited(R"({"ball": 1,)", R"({"ball": -1,)"); }, kVolume, 2,
         "metavol: {scene}: animation.tracks[0].ball: ball -1 is out of range (the scene has 2 balls)\n"},
        {"KeysNotIncreasing", [] { return edited(R"({"frame": 9,)", R"({"frame": 0,)"); }, kVolume, 2,
         "metavol: {scene}: animation.tracks[0].keys[1].frame: frames must be strictly increasing: 0 follows 0\n"},
        {"KeysDecreasing", [] { return edited(R"({"frame": 0,)", R"({"frame": 12,)"); }, kVolume, 2,
         "metavol: {scene}: animation.tracks[0].keys[1].frame: frames must be strictly increasing: 9 follows 12\n"},
        {"TwoTracksOneBall",
         [] {
             return edited(R"("tracks": [)", R"("tracks": [{"ball": 1, "keys": [{"frame": 0, "center": [0, 1, 0]}]},)");
         },
         kVolume, 2, "metavol: {scene}: animation.tracks[1].ball: ball 1 already has a track\n"},
        {"TrackNoKeys",
         [] {
             return edited(R"("keys": [{"frame": 0, "center": [1.2, 0, 0]}, {"frame": 9, "center": [2.5, 0, 0]}])",
                           R"("keys": [])");
         },
         kVolume, 2, "metavol: {scene}: animation.tracks[0].keys: must hold at least one key\n"},
        {"FramesZero", [] { return edited(R"("frames": 10)", R"("frames": 0)"); }, kVolume, 2,
         "metavol: {scene}: animation.frames: must be an integer >= 1 (and at most 100000000), got 0\n"},

        // The preserve block.
        {"PreserveModeUnknown", [] { return edited(R"("mode": "global")", R"("mode": "fast")"); }, kVolume, 2,
         "metavol: {scene}: preserve.mode: must be none, global or local, got \"fast\"\n"},
        {"CoefficientZeroFirst", [] { return edited(R"([4, 4, 2, 1])", R"([0, 4, 2, 1])"); }, kVolume, 2,
         "metavol: {scene}: preserve.coefficients[0]: c_0 must be > 0\n"},
        {"CoefficientNegative", [] { return edited(R"([4, 4, 2, 1])", R"([4, 4, -2, 1])"); }, kVolume, 2,
         "metavol: {scene}: preserve.coefficients[2]: must be >= 0, got -2\n"},
        {"ToleranceNegative", [] { return edited(R"("tolerance": 1e-3)", R"("tolerance": -1e-3)"); }, kVolume, 2,
         "metavol: {scene}: preserve.tolerance: must be > 0, got -0.001\n"},

        // Files that are not there or not files.
        {"MissingFile",
         valid,
         {"volume", "{dir}/absent.json"},
         2,
         "metavol: {dir}/absent.json: cannot open: No such file or directory\n"},
        {"SceneIsDirectory", valid, {"volume", "{dir}"}, 2, "metavol: {dir}: cannot open: it is a directory\n"},

        // Jobs past the cell budget are refused before they start.
        {"DepthPastBudget",
         valid,
         {"volume", "{scene}", "--depth", "30"},
         1,
         "metavol: {scene}: this subdivision would visit about {N} cells, past the budget of 1000000000 "
         "(--cell-budget); use a smaller --depth, a larger --eps or --rel-error\n"},
        {"EpsPastBudget",
         valid,
         {"volume", "{scene}", "--eps", "1e-12"},
         2,
         "metavol: {scene}: eps 1e-12 is too small for the scene: it would need more than 40 levels\n"},
        {"EpsPastSmallBudget",
         valid,
         {"volume", "{scene}", "--eps", "0.001", "--cell-budget", "100000"},
         1,
         "metavol: {scene}: this subdivision would visit about {N} cells, past the budget of 100000 "
         "(--cell-budget); use a smaller --depth, a larger --eps or --rel-error\n"},

        // Bad option values.
        {"ThreadsNotNumber",
         valid,
         {"volume", "{scene}", "--threads", "x"},
         2,
         "metavol: --threads: Value x not in range 0 to 1024\n" + kHelpHint},
        {"ThreadsNegative",
         valid,
         {"volume", "{scene}", "--threads", "-1"},
         2,
         "metavol: --threads: Value -1 not in range 0 to 1024\n" + kHelpHint},
        {"CriterionUnknown",
         valid,
         {"volume", "{scene}", "--criterion", "exact"},
         2,
         "metavol: --criterion: exact not in {tight,range,interval}\n" + kHelpHint},
        {"DepthOutOfRange",
         valid,
         {"volume", "{scene}", "--depth", "41"},
         2,
         "metavol: --depth: Value 41 not in range 0 to 40\n" + kHelpHint},
        {"EpsNegative",
         valid,
         {"volume", "{scene}", "--eps", "-0.1"},
         2,
         "metavol: --eps: must be > 0, got -0.1\n" + kHelpHint},
        {"EpsNotNumber",
         valid,
         {"volume", "{scene}", "--eps", "small"},
         2,
         "metavol: --eps: must be a number, got small\n" + kHelpHint},
        {"FrameNegative",
         valid,
         {"volume", "{scene}", "--frame", "-1"},
         2,
         "metavol: --frame: must be >= 0, got -1\n" + kHelpHint},
        {"FramePastEnd",
         valid,
         {"volume", "{scene}", "--frame", "10"},
         2,
         "metavol: --frame 10: {scene} has 10 frame(s), 0 to 9\n"},
        {"ExclusiveOptions",
         valid,
         {"volume", "{scene}", "--depth", "4", "--eps", "0.1"},
         2,
         "metavol: --eps, --depth and --rel-error exclude each other: give one\n"},
        {"UnknownSubcommand",
         valid,
         {"volumes", "{scene}"},
         2,
         "metavol: unknown subcommand 'volumes' (known: {SUBCOMMANDS})\n" + kHelpHint},

        // The graph reads scenes through the same reader.
        {"GraphRadiusZero",
         [] { return edited(R"([0, 0, 0], "radius": 1.0)", R"([0, 0, 0], "radius": 0)"); },
         {"graph", "{scene}", "--json"},
         2,
         "metavol: {scene}: balls[0].radius: must be > 0, got 0\n"},
        {"GraphFramePastEnd",
         valid,
         {"graph", "{scene}", "--frame", "12"},
         2,
         "metavol: --frame 12: {scene} has 10 frame(s), 0 to 9\n"},

        // animate writes --csv and --params: a bad scene or option writes neither; an output that cannot be
        // written fails with exit 1 and leaves no temporary file beside it.
        {"AnimateBadSceneWritesNoCsv",
         [] { return edited(R"({"ball": 1,)", R"({"ball": 7,)"); },
         {"animate", "{scene}", "--csv", "{dir}/sets.csv", "--params", "{dir}/balls.csv", "--quiet"},
         2,
         "metavol: {scene}: animation.tracks[0].ball: ball 7 is out of range (the scene has 2 balls)\n"},
        {"AnimateBadOptionWritesNoCsv",
         valid,
         {"animate", "{scene}", "--mode", "loose", "--csv", "{dir}/sets.csv", "--quiet"},
         2,
         "metavol: --mode: loose not in {none,global,local}\n" + kHelpHint},
        {"AnimateToleranceZero",
         valid,
         {"animate", "{scene}", "--tolerance", "0", "--csv", "{dir}/sets.csv"},
         2,
         "metavol: --tolerance: must be > 0, got 0\n" + kHelpHint},
        {"AnimateEpsPastBudget",
         valid,
         {"animate", "{scene}", "--eps", "1e-9", "--csv", "{dir}/sets.csv", "--quiet"},
         1,
         "metavol: a lattice of leaf edge 1e-09 would visit about {N} cells to measure frame 0, past the budget of "
         "1000000000 cells; use a larger eps\n"},
        {"AnimateEpsTooFine",
         valid,
         {"animate", "{scene}", "--eps", "1e-14", "--csv", "{dir}/sets.csv", "--quiet"},
         2,
         "metavol: eps 1e-14 is too small for the scene: it would need more than 40 levels\n"},
        {"AnimateCsvMissingDirectory",
         valid,
         {"animate", "{scene}", "--frames", "2", "--csv", "{dir}/missing/sets.csv", "--quiet"},
         1,
         "metavol: cannot write {dir}/missing/sets.csv: No such file or directory\n"},
        {"AnimateCsvIsDirectory",
         valid,
         {"animate", "{scene}", "--frames", "2", "--csv", "{dir}", "--quiet"},
         1,
         "metavol: cannot write {dir}: it is a directory\n"},
        {"AnimateCsvDiskFull",
         valid,
         {"animate", "{scene}", "--frames", "2", "--csv", "/dev/full", "--quiet"},
         1,
         "metavol: cannot write /dev/full: No space left on device\n"},
        {"AnimateParamsDiskFull",
         valid,
         {"animate", "{scene}", "--frames", "2", "--params", "/dev/full", "--quiet"},
         1,
         "metavol: cannot write /dev/full: No space left on device\n"},
        {"AnimateCsvDiskFullByLink",
         valid,
         {"animate", "{scene}", "--frames", "2", "--csv", "{dir}/full.csv", "--quiet"},
         1,
         "metavol: cannot write {dir}/full.csv: No space left on device\n",
         "",
         "animate",
         linkToDevFull("full.csv")},

        // mesh writes --out (and --scene-out): the same promises, and a grid past the memory budget is refused.
        {"MeshBadSceneWritesNothing",
         [] { return edited(R"("threshold": 0.25)", R"("threshold": -1)"); },
         {"mesh", "{scene}", "--resolution", "16", "--out", "{dir}/m.vtp", "--quiet"},
         2,
         "metavol: {scene}: threshold: must be > 0, got -1\n",
         "",
         "mesh"},
        {"MeshUnknownFormat",
         valid,
         {"mesh", "{scene}", "--resolution", "16", "--out", "{dir}/m.xyz", "--quiet"},
         2,
         "metavol: {dir}/m.xyz: unknown mesh format '.xyz': the file must end in .vtp, .ply, .obj or .stl\n",
         "",
         "mesh"},
        {"MeshPastMemoryBudget",
         valid,
         {"mesh", "{scene}", "--resolution", "4096", "--out", "{dir}/m.vtp"},
         1,
         "metavol: isosurface: a grid of 4096 x 2561 x 2561 cells needs about 276675 MB, past the budget of 2000 MB; "
         "use a smaller resolution\n",
         "",
         "mesh"},
        {"MeshMissingDirectory",
         valid,
         {"mesh", "{scene}", "--resolution", "16", "--out", "{dir}/missing/m.vtp", "--quiet"},
         1,
         "metavol: cannot write {dir}/missing/m.vtp: No such file or directory\n",
         "",
         "mesh"},
        {"MeshDiskFull",
         valid,
         {"mesh", "{scene}", "--resolution", "16", "--out", "{dir}/full.vtp", "--quiet"},
         1,
         "metavol: cannot write {dir}/full.vtp: No space left on device\n",
         "",
         "mesh",
         linkToDevFull("full.vtp")},
        // The mesh is written, then the scene cannot be: the mesh is taken back.
        {"MeshSceneOutDiskFull",
         valid,
         {"mesh", "{scene}", "--resolution", "16", "--out", "{dir}/m.stl", "--scene-out", "{dir}/full.json", "--quiet"},
         1,
         "metavol: cannot write {dir}/full.json: No space left on device\n",
         "",
         "mesh",
         linkToDevFull("full.json")},
    };
}

void PrintTo(const BadInput& c, std::ostream* os)
{
    *os << c.name;
}

class BadInputTable : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTable, GivesTheExactMessageAndExitCodeAndLeavesNothingBehind)
{
    const BadInput& c = GetParam();
    if (c.subcommand && !hasSubcommand(c.subcommand))
        GTEST_SKIP() << "this build has no " << c.subcommand;
    TempDir dir;
    const std::string scene = dir.write("scene.json", c.scene());
    if (c.setup)
        c.setup(dir);
    const std::vector<std::string> before = dir.entries();
    std::vector<std::string> args;
    for (const std::string& a : c.args)
        args.push_back(substitute(substitute(a, "scene", scene), "dir", dir.path().string()));

    const RunResult r = runMetavol(args);

    EXPECT_EQ(r.exitCode, c.exitCode) << r.err;
    std::string expected = substitute(substitute(c.err, "scene", scene), "dir", dir.path().string());
    if (expected.find("{SUBCOMMANDS}") != std::string::npos)
        expected = substitute(expected, "SUBCOMMANDS", subcommands());
    EXPECT_TRUE(matchesMessage(r.err, expected)) << "stderr:   " << r.err << "expected: " << expected;
    if (!c.outContains.empty())
        EXPECT_NE(r.out.find(c.outContains), std::string::npos) << r.out;
    if (c.exitCode != 0)
        EXPECT_EQ(r.out, "");
    EXPECT_EQ(dir.entries(), before) << "a partial or temporary file was left behind";
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTable, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadInput>& info) { return std::string(info.param.name); });

TEST(BadInputTable, HoldsAtLeastThirtyCases)
{
    EXPECT_GE(cases().size(), 30u);
}

// A scene of one ball repeated, written in large blocks so that even ten million balls take a second.
std::string writeBalls(const TempDir& dir, size_t balls)
{
    const std::string path = dir.file("many.json");
    std::ofstream out(path, std::ios::binary);
    out << R"({"format": "metavol-scene", "version": 1, "kernel": "murakami", "threshold": 0.25, "balls": [)";
    const std::string ball = R"({"center":[0,0,0],"radius":1,"density":1},)";
    std::string block;
    for (int k = 0; k < 4096; ++k)
        block += ball;
    size_t left = balls - 1;
    for (; left >= 4096; left -= 4096)
        out.write(block.data(), std::streamsize(block.size()));
    for (; left > 0; --left)
        out << ball;
    out << R"({"center":[0,0,0],"radius":1,"density":1}]})";
    return path;
}

// One more than kMaxBalls: refused while parsing, before a million-ball document is built and kept.
TEST(BadInputLimits, OneMillionAndOneBallsAreRefusedWithTheLimit)
{
    TempDir dir;
    const std::string path = writeBalls(dir, 1'000'001);
    const RunResult r = runMetavol({"volume", path, "--depth", "2"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "metavol: " + path + ": balls: holds more than 1000000 balls, the most a scene may have\n");
}

// Ten million balls: the file's size alone refuses it, before it is read.
TEST(BadInputLimits, TenMillionBallsAreRefusedByTheFileSize)
{
    TempDir dir;
    const std::string path = writeBalls(dir, 10'000'000);
    const auto bytes = std::filesystem::file_size(path);
    const RunResult r = runMetavol({"volume", path, "--depth", "2"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err, "metavol: " + path + ": the file has " + std::to_string(bytes) +
                         " bytes; a scene file may have at most 268435456 bytes (256 MiB)\n");
}

} // namespace
} // namespace mv::test

namespace mv::test {
namespace {

// The conventions of desktop programs: --version, and a scene file as the only argument opens it.
TEST(Conventions, VersionPrintsTheProjectsVersion)
{
    const RunResult r = runMetavol({"--version"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, std::string("metavol ") + METAVOL_VERSION + "\n");
}

TEST(Conventions, ASceneFileAloneOpensItAsGuiDoes)
{
    // Without a display the window cannot open: the same message as `metavol gui FILE`, which shows the file was
    // taken as the scene to open, not refused as a subcommand.
    const std::vector<std::string> noDisplay{"DISPLAY=", "WAYLAND_DISPLAY=", "QT_QPA_PLATFORM="};
    const RunResult alone = runMetavol({data("drops-38.json")}, noDisplay);
    if (!hasSubcommand("gui")) {
        EXPECT_EQ(alone.exitCode, 0) << alone.err; // no window in this build: its volume
        return;
    }
    const RunResult gui = runMetavol({"gui", data("drops-38.json")}, noDisplay);
    EXPECT_EQ(alone.exitCode, gui.exitCode);
    EXPECT_EQ(alone.err, gui.err);
    EXPECT_NE(alone.err.find("no display"), std::string::npos) << alone.err;
    // A name that is no file is still an unknown subcommand.
    EXPECT_EQ(runMetavol({"no-such-scene.json"}).exitCode, 2);
}

} // namespace
} // namespace mv::test
