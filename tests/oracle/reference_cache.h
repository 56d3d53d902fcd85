#pragma once
// Oracle volumes are slow to compute (seconds to minutes a scene, a turned scene the slowest), so the tests
// and benchmarks keep them in a file keyed by the scene's exact numbers and the tolerance. The file in the
// repository, tests/oracle/references.txt, is written by the oracle alone; a scene it lacks is computed and
// appended.
#include "oracle/ray_volume.h"

#include <string>

namespace mv::oracle {

// The tolerance the references are computed to: a hundredth of the smallest target a test or a benchmark
// compares against, so that the reference's own error cannot decide a comparison.
constexpr double kReferenceTolerance = 1e-8;

// The oracle's volume of the scene to the relative tolerance, from the file at path when it holds this
// scene, else computed and appended to it with the name as a comment (an empty path: no file).
double cachedRayVolume(const OracleScene& scene, double relTolerance, const std::string& path,
                       const std::string& name = {});

// The reference volume of a scene at kReferenceTolerance, from the references file.
double referenceVolume(const OracleScene& scene, const std::string& name = {});

// The references file: $METAVOL_ORACLE_CACHE, else the repository's tests/oracle/references.txt.
std::string referencesFile();

} // namespace mv::oracle
