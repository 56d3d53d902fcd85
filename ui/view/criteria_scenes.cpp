#include "ui/view/criteria_scenes.h"

#include "ui/frame/compute_snapshot.h"
#include "ui/view/layer.h"
#include "ui/view/scene_view.h"

#include <vtkRenderer.h>

#include <cstdio>

namespace mv::ui {

namespace {
constexpr std::array<Criterion, 3> kCriteria{Criterion::Range, Criterion::Interval, Criterion::Tight};
constexpr std::array<const char*, 3> kTitles{"range (Fig. 2)", "interval (Sect. 3.1)", "tight (Sect. 3.2)"};
} // namespace

CriteriaText fillCriteriaViews(std::array<std::unique_ptr<SceneView>, 3>& views, const Scene& scene, int frame,
                               const std::vector<Ball>& balls, const ViewParameters& parameters, int depthLimit,
                               bool resetCameras, const SectionPlane& section)
{
    CriteriaText text;
    LayerSet layers;
    layers.on.fill(false);
    layers[Layer::Octree] = true;
    layers[Layer::Centres] = true;
    layers[Layer::Cube] = true;
    for (size_t k = 0; k < 3; ++k) {
        ViewParameters p = parameters;
        p.subdivision.criterion = kCriteria[k];
        p.relError = 0;
        p.surface = false;
        const FrameSnapshot s = computeSnapshot(scene, frame, p, &balls);
        const CellCounts& c = s.octree.result.cells;
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s: %llu cells visited,\n%llu inside, %llu undetermined", kTitles[k],
                      static_cast<unsigned long long>(c.visited), static_cast<unsigned long long>(c.inside),
                      static_cast<unsigned long long>(c.undetermined));
        text.captions[k] = buf;
        text.levelTables[k] = levelTable(s.levels);
        views[k]->setLayers(layers);
        views[k]->setDepthLimit(depthLimit < 0 ? 1 << 20 : depthLimit);
        views[k]->setCaption(text.captions[k]);
        views[k]->setSideText(text.levelTables[k]);
        views[k]->renderer()->SetViewport(k / 3.0, 0, (k + 1) / 3.0, 1);
        views[k]->setSection(section);
        views[k]->setSnapshot(scene, s);
        if (resetCameras) {
            views[k]->resetCamera();
            views[k]->setSection(SectionPlane{}); // oriented again for the new camera
            views[k]->setSection(section);
        }
    }
    // One camera for all three, so that they turn together.
    for (size_t k = 1; k < 3; ++k)
        views[k]->renderer()->SetActiveCamera(views[0]->renderer()->GetActiveCamera());
    return text;
}

std::string levelTable(const std::vector<RecordedLevel>& levels)
{
    std::string table = "level  inside  undet.   split  outside";
    char row[96];
    for (size_t l = 0; l < levels.size(); ++l) {
        const RecordedLevel& c = levels[l];
        std::snprintf(row, sizeof row, "\n%5zu %7llu %7llu %7llu %8llu", l, static_cast<unsigned long long>(c.inside),
                      static_cast<unsigned long long>(c.undetermined), static_cast<unsigned long long>(c.split),
                      static_cast<unsigned long long>(c.outside));
        table += row;
    }
    return table;
}

} // namespace mv::ui
