#pragma once
#include "scene/particle_positions.h"

#include <memory>
#include <string>

namespace mv {

// Reads a NumPy .npy file (format versions 1 to 3) of shape (frames, balls, 3), little-endian float32 or
// float64 in C order: what numpy.save writes for a simulation's positions. The file is mapped, not read: its
// data is never copied, and only the frames used are paged in. Throws InputError "FILE: reason" for anything
// else: not a .npy file, a truncated or malformed header, another dtype, byte order or layout, another shape,
// or a data size that does not match the shape. The values are checked when a scene takes them (usePositions).
std::shared_ptr<const ParticlePositions> readPositionsNpy(const std::string& path);

// Writes the positions into `file` as a .npy (version 1.0, its precision, C order) that readPositionsNpy and
// numpy.load read back bit for bit. Throws IoError naming `target`, the file the writing stands for.
void writePositionsNpy(const ParticlePositions& positions, const std::string& file, const std::string& target);

} // namespace mv
