#pragma once
// A scene's frame as the oracle reads it: only the scene's plain data crosses, no engine code.
#include "oracle/ray_volume.h"
#include "scene/scene.h"

namespace mv::oracle {

OracleScene oracleScene(const Scene& scene, int frame = 0);
OracleScene oracleScene(const std::string& kernel, double threshold, const std::vector<Ball>& balls);

} // namespace mv::oracle
