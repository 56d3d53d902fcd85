#include "oracle/reference_cache.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace mv::oracle {

namespace {

// FNV-1a over the scene's exact bits: the same numbers give the same key.
std::string keyOf(const OracleScene& scene, double relTolerance)
{
    uint64_t h = 1469598103934665603ull;
    const auto mix = [&](const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) {
            h ^= p[i];
            h *= 1099511628211ull;
        }
    };
    mix(scene.kernel.data(), scene.kernel.size());
    mix(&scene.threshold, sizeof scene.threshold);
    mix(&relTolerance, sizeof relTolerance);
    for (const OracleBall& b : scene.balls) {
        mix(b.center.data(), sizeof b.center);
        mix(&b.radius, sizeof b.radius);
        mix(&b.density, sizeof b.density);
        mix(b.halfAxis.data(), sizeof b.halfAxis);
        // A ball's and a world-axis capsule's keys stay as they were; the other types add their frame.
        if (b.type == ElementType::Plane || b.type == ElementType::Ellipsoid || b.type == ElementType::Cube ||
            (b.type == ElementType::Capsule && b.halfAxis == std::array<double, 3>{})) {
            const int type = int(b.type);
            mix(&type, sizeof type);
            mix(b.size.data(), sizeof b.size);
            mix(b.rotation.data(), sizeof b.rotation);
        }
    }
    char text[32];
    std::snprintf(text, sizeof text, "%016llx", (unsigned long long)h);
    return text;
}

} // namespace

std::string referencesFile()
{
    const char* env = std::getenv("METAVOL_ORACLE_CACHE");
    return env && *env ? env : METAVOL_ORACLE_REFERENCES;
}

double referenceVolume(const OracleScene& scene, const std::string& name)
{
    return cachedRayVolume(scene, kReferenceTolerance, referencesFile(), name);
}

double cachedRayVolume(const OracleScene& scene, double relTolerance, const std::string& cachePath,
                       const std::string& name)
{
    const std::string key = keyOf(scene, relTolerance);
    if (!cachePath.empty()) {
        std::ifstream in(cachePath);
        std::string line;
        while (std::getline(in, line)) {
            std::istringstream fields(line);
            std::string k;
            double v = 0;
            if (fields >> k >> v && k == key)
                return v;
        }
    }
    const double volume = rayVolume(scene, relTolerance).volume;
    if (!cachePath.empty()) {
        std::ofstream out(cachePath, std::ios::app);
        char text[64];
        std::snprintf(text, sizeof text, " %.17g", volume);
        out << key << text << (name.empty() ? "" : " " + name) << "\n";
    }
    return volume;
}

} // namespace mv::oracle
