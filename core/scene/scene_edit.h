#pragma once
#include "scene/scene.h"

namespace mv {

// Puts ball's centre at `center` as seen at `frame`: an untracked ball's centre is set; a tracked ball's
// whole track is shifted by the difference, so its motion keeps its shape (an edit in the window, at any
// frame, then shows where it was made). Throws InputError for a ball index out of range.
void moveBallAtFrame(Scene& scene, size_t ball, int frame, const Vec3& center);

} // namespace mv
