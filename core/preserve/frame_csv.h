#pragma once
#include "number_text.h"
#include "preserve/animation.h"

#include <string>

namespace mv {

// The animation's tables as docs/cli.md fixes them, for `metavol animate` and the window's Export menu.
// Numbers are the shortest text that reads back to the same double.

// "frame,set,balls,target,volume,rel_error,mu,evaluations,seconds\n"
std::string setsCsvHeader();
// One row per set of the frame; balls joined by ';'.
void appendSetRows(std::string& csv, const FrameResult& frame);

// "frame,ball,x,y,z,radius,density,weight,set\n", and with axes (a scene with capsules)
// ",axis_x,axis_y,axis_z" at the end: the columns before stay as they are for the readers of point scenes.
std::string ballsCsvHeader(bool axes = false);
// One row per ball of the frame, with its half-axis (0,0,0 for a point ball) when axes.
void appendBallRows(std::string& csv, const FrameResult& frame, bool axes = false);

// "0;4;7": ball indices joined by ';'.
std::string joinedIndices(const std::vector<uint32_t>& ids);

} // namespace mv
