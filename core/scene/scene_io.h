#pragma once
#include "scene/scene.h"

#include <string>

namespace mv {

// Largest scene a file may hold; past it a file is refused before anything is built from it.
constexpr size_t kMaxBalls = 1'000'000;

// Reads a metavol-scene version 1 file (../shared/SCENE_FORMAT.md). Throws InputError with
// "FILE: KEY.PATH: reason" for a file that breaks a rule.
Scene readScene(const std::string& path);

// The same, from text; sourceName stands for the file in messages.
Scene parseScene(const std::string& text, const std::string& sourceName);

// The scene as metavol-scene JSON; doubles are written so that they read back bit-identical.
std::string sceneToJson(const Scene& scene);

// Writes the scene atomically; throws IoError when it cannot.
void writeScene(const Scene& scene, const std::string& path);

} // namespace mv
