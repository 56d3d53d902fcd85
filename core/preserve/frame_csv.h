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

// Which columns the balls table has: the point scene's nine, then a capsule's axis (scene format version 2),
// then an element's type, size and rotation (version 3). Each adds at the end, so the columns before stay as
// they are for the readers of older scenes.
enum class BallColumns { Points, Axes, Elements };
BallColumns ballColumnsOf(const Scene& scene);

// "frame,ball,x,y,z,radius,density,weight,set\n", with ",axis_x,axis_y,axis_z" for Axes and Elements, and
// ",type,size_x,size_y,size_z,rotation_w,rotation_x,rotation_y,rotation_z" for Elements.
std::string ballsCsvHeader(BallColumns columns = BallColumns::Points);
// One row per ball of the frame, with its half-axis (0,0,0 for all but a capsule) and its element columns as
// the header has them.
void appendBallRows(std::string& csv, const FrameResult& frame, BallColumns columns = BallColumns::Points);

// "0;4;7": ball indices joined by ';'.
std::string joinedIndices(const std::vector<uint32_t>& ids);

} // namespace mv
