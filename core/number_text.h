#pragma once
#include <string>

namespace mv {

// A number as messages and reports print it: `digits` significant digits, no trailing zeros (printf's %g).
std::string human(double v, int digits = 6);

// The shortest text that reads back to the same double: for the files other programs read.
std::string exactNumber(double v);

} // namespace mv
