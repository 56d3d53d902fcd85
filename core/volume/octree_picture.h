#pragma once
#include "field/field.h"
#include "volume/octree_volume.h"

#include <cstdint>
#include <vector>

namespace mv {

// Cells recorded at one octree level, by the state the subdivision gave them there.
struct RecordedLevel {
    uint64_t inside = 0;
    uint64_t outside = 0;
    uint64_t undetermined = 0; // finest undetermined cells
    uint64_t split = 0;        // undetermined above the finest level: subdivided further
};

// The subdivision as a picture shows it (Fig. 2): recorded on the paper's axis-aligned lattice, with the
// cells' boxes and the root cube in scene coordinates, and the cells of each level by state.
struct OctreePicture {
    OctreeRecord octree;
    Box root;
    std::vector<RecordedLevel> levels; // index = level
};

// Which subdivision a picture records: the options' own depth, capped at maxDepth (deeper pictures are too
// many cells to draw); depth 0 (the root cube alone, which the cube outline and the camera still need) when
// cells are not wanted. A picture's depth is a teaching setting: no reported volume comes from it.
SubdivisionOptions pictureOptions(SubdivisionOptions options, bool cellsWanted, int maxDepth);

// Records the picture of options' subdivision, up to maxCells cells (the record says when it stopped).
// A field without balls gives an empty picture.
OctreePicture recordPicture(const Field& field, const SubdivisionOptions& options, size_t maxCells);

} // namespace mv
