#pragma once
#include "ui/frame/frame_snapshot.h"
#include "ui/frame/view_parameters.h"
#include "ui/view/layer.h"

#include <memory>
#include <string>
#include <utility>

class vtkRenderer;

namespace mv::ui {

// The view's 2D overlays: the legend of what the shown layers mean, and the caption at the top (the scene,
// the frame and its sets, or a lecture step). Both keep their share of a small picture and grow on a
// projector.
class ViewOverlays {
public:
    explicit ViewOverlays(vtkRenderer* renderer);
    ~ViewOverlays();
    ViewOverlays(const ViewOverlays&) = delete;
    ViewOverlays& operator=(const ViewOverlays&) = delete;

    // insideLevels: the coarsest and finest levels of the inside cells drawn (their shades).
    void buildLegend(const FrameSnapshot& snapshot, const LayerSet& layers, std::pair<int, int> insideLevels);
    // Text at the right edge (the criteria's counts per level); empty for none.
    void setSideText(const std::string& text);
    void setCaption(const std::string& text);
    // Type larger than the view's size alone asks for (lecture mode, a third of a window).
    void setFontScale(double scale) { fontScale_ = scale; }
    // Sizes and places both for the renderer's size; called before each render, and by the renderer itself when
    // a render finds its size changed (a resized window re-renders without asking the view).
    void place();

private:
    struct Internals;
    std::unique_ptr<Internals> d_;
    double fontScale_ = 1.0;
};

} // namespace mv::ui
