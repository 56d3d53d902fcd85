#pragma once
#include "preserve/animation.h"

#include <string>

namespace mv {

// The animation's tables as docs/cli.md fixes them, for `metavol animate` and the window's Export menu.
// Numbers are the shortest text that reads back to the same double.

// "frame,set,balls,target,volume,rel_error,mu,evaluations,seconds\n"
std::string setsCsvHeader();
// One row per set of the frame; balls joined by ';'.
void appendSetRows(std::string& csv, const FrameResult& frame);

// "frame,ball,x,y,z,radius,density,weight,set\n"
std::string ballsCsvHeader();
// One row per ball of the frame.
void appendBallRows(std::string& csv, const FrameResult& frame);

// "0;4;7": ball indices joined by ';'.
std::string joinedIndices(const std::vector<uint32_t>& ids);

// Shortest text that reads back to the same double.
std::string exactNumber(double v);

} // namespace mv
