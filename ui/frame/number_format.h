#pragma once
#include "number_text.h"

#include <QString>

namespace mv::ui {

// A number as the window shows it: human()'s six significant digits, enough to tell edits apart.
inline QString humanText(double v, int digits = 6)
{
    return QString::fromStdString(human(v, digits));
}

} // namespace mv::ui
