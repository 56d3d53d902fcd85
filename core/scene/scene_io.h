#pragma once
#include "scene/scene.h"

#include <cstdint>
#include <optional>
#include <string>

namespace mv {

// Largest scene a file may hold; past it a file is refused before anything is built from it.
constexpr size_t kMaxBalls = 1'000'000;

// Largest scene file read: a million balls written compactly take about 60 MB, indented about 150 MB;
// the limit keeps the parsed document (several times the text) well inside memory.
constexpr uint64_t kMaxSceneBytes = 256ull << 20;

// Largest animation.frames, and largest key frame.
constexpr long long kMaxFrames = 100'000'000;

// Coordinates, radii, densities and T0 are limited in magnitude so that the volumes (R^3), the squared
// distances and 1/R^2 the engine computes from them stay finite doubles: at most kMaxMagnitude in
// magnitude, and radius, density and T0 at least kMinPositive.
constexpr double kMaxMagnitude = 1e100;
constexpr double kMinPositive = 1e-100;

// Why a number breaks that rule ("must be finite", "must be > 0", ...), or empty when it holds. The reader
// and the window's edits both ask here, so a value the window takes is one the file would take.
std::string numberProblem(double value, bool positive);

// Why a capsule's half-axis, whose coordinates numberProblem accepts, is no axis ("must be [0, 0, 0] or at
// least 1e-100 long"), or empty when it is one.
std::string axisProblem(const Vec3& axis);

// Why a number of frames is refused ("must be an integer >= 1 ..."), or empty.
std::string frameCountProblem(long long frames);

// Why a track key's frame is refused, after the key at `previous` (none for the first key), or empty.
std::string keyFrameProblem(long long frame, std::optional<int> previous);

// Reads a metavol-scene version 1, 2 or 3 file (docs/scene-format.md). Throws InputError with
// "FILE: KEY.PATH: reason" for a file that breaks a rule.
Scene readScene(const std::string& path);

// The same, from text; sourceName stands for the file in messages.
Scene parseScene(const std::string& text, const std::string& sourceName);

// The scene as metavol-scene JSON; doubles are written so that they read back bit-identical. Positions are
// named by positionsFile when given, else by their file's absolute path; positions in memory with no file
// and no positionsFile are refused (InputError): JSON names a .npy file for them.
std::string sceneToJson(const Scene& scene, const std::string& positionsFile = {});

// Writes the scene atomically; throws IoError when it cannot. Positions in memory (from arrays, or edited)
// are written beside it as STEM.positions.npy, which the scene names; both files change together.
void writeScene(const Scene& scene, const std::string& path);

} // namespace mv
