#include "volume/octree_picture.h"

#include <algorithm>

namespace mv {

SubdivisionOptions pictureOptions(SubdivisionOptions options, bool cellsWanted, int maxDepth)
{
    if (!cellsWanted)
        options.depth = 0;
    else
        options.depth = std::min(options.depth, maxDepth);
    options.eps = 0;
    options.placement = paperPlacement();
    return options;
}

OctreePicture recordPicture(const Field& field, const SubdivisionOptions& options, size_t maxCells)
{
    OctreePicture p;
    if (field.balls().empty())
        return p;
    p.octree = recordOctree(field, options, maxCells);
    moveToScene(p.octree);
    p.root = sceneRoot(p.octree.result.lattice);
    int deepest = 0;
    for (const OctreeCell& c : p.octree.cells)
        deepest = std::max(deepest, c.level);
    p.levels.assign(p.octree.cells.empty() ? 0 : size_t(deepest) + 1, {});
    for (const OctreeCell& c : p.octree.cells) {
        RecordedLevel& l = p.levels[size_t(c.level)];
        if (c.split)
            ++l.split;
        else if (c.state == CellState::Inside)
            ++l.inside;
        else if (c.state == CellState::Outside)
            ++l.outside;
        else
            ++l.undetermined;
    }
    return p;
}

} // namespace mv
