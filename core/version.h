#pragma once

namespace mv {

// MetaVol's version, as CMake's project() gives it (--version, the About box, the .deb).
constexpr const char* kVersion = METAVOL_VERSION;

} // namespace mv
