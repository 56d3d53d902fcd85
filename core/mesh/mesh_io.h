#pragma once
#include "io/file_set.h"
#include "mesh/triangle_mesh.h"

#include <string>

namespace mv {

enum class MeshFormat {
    Vtp, // VTK XML polydata (ParaView), binary appended, with normals when the mesh has them
    Ply, // binary little-endian PLY (Blender, MeshLab)
    Obj, // Wavefront OBJ, text
    Stl, // binary STL: no shared corners; a reader merges equal corners back
};

// The format named by the file's ending (.vtp, .ply, .obj or .stl, any case); throws InputError naming the
// path otherwise.
MeshFormat meshFormatOf(const std::string& path);
const char* extensionOf(MeshFormat format); // ".vtp", ...

// Writes the mesh with VTK's writer for the format, atomically: VTK writes a temporary file beside the target
// (io/temp_file.h), which is then renamed over it; devices are written in place. Throws IoError naming the
// path when it cannot.
void writeMesh(const TriangleMesh& mesh, const std::string& path, MeshFormat format);
void writeMesh(const TriangleMesh& mesh, const std::string& path);

// The mesh as one file of a set written together (io/file_set.h): VTK writes it into the set's temporary, or
// in place when the target is a device.
FileToWrite meshFile(const TriangleMesh& mesh, const std::string& target, MeshFormat format);

// Reads a mesh with VTK's reader for its ending (STL corners merged); throws InputError when it cannot.
TriangleMesh readMesh(const std::string& path);

} // namespace mv
