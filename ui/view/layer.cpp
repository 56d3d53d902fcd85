#include "ui/view/layer.h"

#include "error.h"

#include <sstream>

namespace mv::ui {

namespace {
struct LayerInfo {
    const char* name;
    const char* title;
};
constexpr std::array<LayerInfo, kLayerCount> kLayers{{
    {"centres", "Ball centres"},
    {"influence", "Influence spheres"},
    {"edges", "Graph edges"},
    {"octree", "Octree cells"},
    {"outside", "Outside cells"},
    {"cube", "Bounding cube"},
    {"legend", "Legend"},
    {"surface", "Isosurface"},
}};
} // namespace

LayerSet firstLayers()
{
    LayerSet layers;
    layers[Layer::Influence] = false;
    layers[Layer::Surface] = true;
    return layers;
}

const char* layerName(Layer layer)
{
    return kLayers[size_t(layer)].name;
}
const char* layerTitle(Layer layer)
{
    return kLayers[size_t(layer)].title;
}

std::optional<Layer> layerFromName(const std::string& name)
{
    for (size_t i = 0; i < kLayerCount; ++i)
        if (name == kLayers[i].name)
            return Layer(i);
    return std::nullopt;
}

std::string layerList()
{
    std::string s;
    for (size_t i = 0; i < kLayerCount; ++i)
        s += (i ? "," : "") + std::string(kLayers[i].name);
    return s;
}

LayerSet parseLayers(const std::string& list)
{
    LayerSet set;
    set.on.fill(false);
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ',')) {
        if (item.empty())
            continue;
        const auto layer = layerFromName(item);
        if (!layer)
            throw InputError("--layers: unknown layer '" + item + "' (layers: " + layerList() + ")");
        set[*layer] = true;
    }
    return set;
}

} // namespace mv::ui
