#pragma once
#include <QString>

namespace mv::ui {

// A number as the window shows it: six significant digits, enough to tell edits apart.
inline QString human(double v)
{
    return QString::number(v, 'g', 6);
}

} // namespace mv::ui
