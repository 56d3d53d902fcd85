#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace mv::ui {

// The 3D view's layers, in toolbar and --layers order.
enum class Layer { Centres, Influence, Edges, Octree, OutsideCells, Cube, Legend, Surface, Count };

constexpr size_t kLayerCount = size_t(Layer::Count);

// Name for --layers and menus: centres, influence, edges, octree, outside, cube, legend, surface.
const char* layerName(Layer layer);
const char* layerTitle(Layer layer);
std::optional<Layer> layerFromName(const std::string& name);

struct LayerSet {
    std::array<bool, kLayerCount> on{true, true, true, false, false, true, true, false};
    bool operator[](Layer l) const { return on[size_t(l)]; }
    // Either octree layer: its cells must be recorded and may be picked.
    bool octree() const { return on[size_t(Layer::Octree)] || on[size_t(Layer::OutsideCells)]; }
    bool& operator[](Layer l) { return on[size_t(l)]; }
};

// "centres,edges,octree" -> that set; throws InputError naming an unknown layer.
LayerSet parseLayers(const std::string& list);
std::string layerList();

// The layers of the window's first picture: the liquid, the thing MetaVol is about, with the centres, the
// graph and the cube; the influence spheres would hide it.
LayerSet firstLayers();

} // namespace mv::ui
