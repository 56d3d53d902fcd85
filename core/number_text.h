#pragma once
#include <cstdio>
#include <string>

namespace mv {

// A number as messages and reports print it: six significant digits, no trailing zeros ("%g").
inline std::string human(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

} // namespace mv
