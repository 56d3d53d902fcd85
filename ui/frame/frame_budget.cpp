#include "ui/frame/frame_budget.h"

namespace mv::ui {

namespace {
// What the frame budget's messages tell a user to do: the command line measures past it.
constexpr const char* kFrameBudgetOption = "the window's frame budget; metavol volume --term-budget goes further";
} // namespace

FrameBudget::FrameBudget(uint64_t termsPerPart)
    : picture(termsPerPart, kFrameBudgetOption), volume(termsPerPart, kFrameBudgetOption),
      surface(termsPerPart, kFrameBudgetOption)
{
}

void FrameBudget::requestStop()
{
    picture.requestStop();
    volume.requestStop();
    surface.requestStop();
}

} // namespace mv::ui
