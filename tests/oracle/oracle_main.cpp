// metavol_oracle: the independent reference volume of a scene's frame (tests and benchmarks only).
// Usage: metavol_oracle SCENE [FRAME] [REL_TOLERANCE]
#include "oracle/scene_oracle.h"

#include "scene/scene_io.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: metavol_oracle SCENE [FRAME] [REL_TOLERANCE]\n");
        return 2;
    }
    try {
        const mv::Scene scene = mv::readScene(argv[1]);
        const int frame = argc > 2 ? std::atoi(argv[2]) : 0;
        const double tolerance = argc > 3 ? std::atof(argv[3]) : 1e-8;
        const auto start = std::chrono::steady_clock::now();
        const mv::oracle::OracleResult r = mv::oracle::rayVolume(mv::oracle::oracleScene(scene, frame), tolerance);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("{\"volume\": %.17g, \"error_estimate\": %.3g, \"rays\": %llu, \"seconds\": %.3f}\n", r.volume,
                    r.errorEstimate, (unsigned long long)r.rays, seconds);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "metavol_oracle: %s\n", e.what());
        return 2;
    }
}
