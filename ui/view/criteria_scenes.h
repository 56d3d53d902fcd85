#pragma once
#include "scene/scene.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/section_plane.h"
#include "volume/octree_picture.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace mv::ui {

class SceneView;

// What fillCriteriaViews drew: a caption with the cell counts, and the counts per level, per criterion.
struct CriteriaText {
    std::array<std::string, 3> captions;
    std::array<std::string, 3> levelTables;
};

// Fills the three views of a window with the criteria, each with its counts per level at its side; shared by
// CriteriaView and `metavol render --criteria`.
CriteriaText fillCriteriaViews(std::array<std::unique_ptr<SceneView>, 3>& views, const Scene& scene, int frame,
                               const std::vector<Ball>& balls, const ViewParameters& parameters, int depthLimit,
                               bool resetCameras, const SectionPlane& section = {});

// The counts per level as lines of columns: level, inside, undetermined (finest), split, outside.
std::string levelTable(const std::vector<RecordedLevel>& levels);

} // namespace mv::ui
