#pragma once
#include "scene/scene.h"

namespace mv {

// Puts ball's centre at `center` as seen at `frame`: an untracked ball's centre is set; a tracked ball's
// whole track, or a ball's centres in the positions, are shifted by the difference, so its motion keeps its
// shape (an edit in the window, at any frame, then shows where it was made). Shifted positions are a copy in
// memory, which writeScene saves beside the scene. Throws InputError for a ball index out of range.
void moveBallAtFrame(Scene& scene, size_t ball, int frame, const Vec3& center);

// One number of a ball, as the window's table edits it.
enum class BallValue { X, Y, Z, Radius, Density };

// x, y, z, R or q.
const char* ballValueName(BallValue which);

// Sets one number of a ball as seen at `frame` (a coordinate moves the ball as moveBallAtFrame does). Throws
// InputError ("ball 3: R must be > 0") for a value the scene file would refuse, leaving the scene as it was.
void setBallValue(Scene& scene, size_t ball, int frame, BallValue which, double value);

} // namespace mv
