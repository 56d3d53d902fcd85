#include "ui/panels/volume_plot_lines.h"

#include <vtkPen.h>

#include <algorithm>

namespace mv::ui {

namespace {

constexpr size_t kMostSets = 6;

double percentFrom(double volume, double target)
{
    return target > 0 ? 100.0 * (volume - target) / target : 0.0;
}

// "set 2", or "sets 1+3" where the solver's set joins sets the panel shows apart (a merge).
std::string setName(const SetResult& set, const std::vector<uint32_t>& setOf, size_t fallback)
{
    std::vector<uint32_t> shown;
    for (uint32_t b : set.balls)
        if (b < setOf.size())
            shown.push_back(setOf[b]);
    std::sort(shown.begin(), shown.end());
    shown.erase(std::unique(shown.begin(), shown.end()), shown.end());
    if (shown.empty())
        return "set " + std::to_string(fallback + 1);
    std::string name = shown.size() == 1 ? "set " : "sets ";
    for (size_t i = 0; i < shown.size(); ++i)
        name += (i ? "+" : "") + std::to_string(shown[i] + 1);
    return name;
}

size_t panelSet(const SetResult& set, const std::vector<uint32_t>& setOf, size_t fallback)
{
    const uint32_t first = set.balls.front();
    return first < setOf.size() ? setOf[first] : fallback;
}

void addSets(const FrameSeries& s, size_t frame, const std::vector<uint32_t>& setOf, std::vector<PlotLine>& lines)
{
    const auto& shownSets = s.preserved[frame].sets;
    if (shownSets.size() <= 1)
        return;
    for (size_t k = 0; k < shownSets.size() && k < kMostSets; ++k) {
        const uint32_t key = shownSets[k].balls.front();
        PlotLine line{
            setName(shownSets[k], setOf, k), {}, setColour(panelSet(shownSets[k], setOf, k)), 1.5f, vtkPen::SOLID_LINE};
        for (const FrameResult& fr : s.preserved) {
            const bool there = key < fr.balls.size();
            line.y.push_back(there ? fr.sets[fr.balls[key].set].relativeError() * 100.0 : 0.0);
        }
        lines.push_back(std::move(line));
    }
}

} // namespace

std::vector<PlotLine> plotLines(const FrameSeries& s, size_t frame, const std::vector<uint32_t>& setOf, PlotView view)
{
    const bool drift = view == PlotView::Drift;
    PlotLine target{
        drift ? "target (0 %)" : "target (sum of sets)", {}, {0.1, 0.1, 0.1}, 2.0f, vtkPen::DASH_LINE, true};
    PlotLine reached{std::string("reached, ") + toString(s.options.mode) + " preservation",
                     {},
                     {0.16, 0.42, 0.80},
                     2.5f,
                     vtkPen::SOLID_LINE};
    PlotLine none{"without preservation", {}, {0.85, 0.25, 0.2}, 2.0f, vtkPen::SOLID_LINE};
    for (size_t f = 0; f < s.preserved.size(); ++f) {
        const double goal = s.preserved[f].totalTarget;
        const double unpreserved = f < s.unpreserved.size() ? s.unpreserved[f].totalVolume : 0.0;
        target.y.push_back(drift ? 0.0 : goal);
        reached.y.push_back(drift ? percentFrom(s.preserved[f].totalVolume, goal) : s.preserved[f].totalVolume);
        none.y.push_back(drift ? percentFrom(unpreserved, goal) : unpreserved);
    }
    std::vector<PlotLine> lines{target, reached, none};
    if (drift && frame < s.preserved.size())
        addSets(s, frame, setOf, lines);
    return lines;
}

} // namespace mv::ui
