#include "mesh/mesh_io.h"

#include "error.h"
#include "io/atomic_file.h"
#include "io/temp_file.h"
#include "mesh/internal/vtk_conversion.h"

#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkOBJWriter.h>
#include <vtkPLYReader.h>
#include <vtkPLYWriter.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mv {

namespace {

std::string lowerExtension(const std::string& path)
{
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// Hears a VTK algorithm's ErrorEvent, which some readers raise for a bad file with no error code. An observed
// error is not printed: the caller gets an exception instead.
class ErrorObserver : public vtkCommand {
public:
    static ErrorObserver* New() { return new ErrorObserver; }
    void Execute(vtkObject*, unsigned long, void* data) override
    {
        failed = true;
        if (data && message.empty())
            message = static_cast<const char*>(data);
    }
    bool failed = false;
    std::string message;
};

template <typename Writer>
bool writeWith(Writer* writer, vtkPolyData* poly, const std::string& path)
{
    vtkNew<ErrorObserver> errors;
    writer->AddObserver(vtkCommand::ErrorEvent, errors);
    writer->SetInputData(poly);
    writer->SetFileName(path.c_str());
    return writer->Write() == 1 && writer->GetErrorCode() == 0 && !errors->failed;
}

bool writeFormat(vtkPolyData* poly, const std::string& file, MeshFormat format)
{
    switch (format) {
    case MeshFormat::Vtp: {
        vtkNew<vtkXMLPolyDataWriter> w;
        w->SetDataModeToAppended();
        return writeWith(w.Get(), poly, file);
    }
    case MeshFormat::Ply: {
        vtkNew<vtkPLYWriter> w;
        w->SetFileTypeToBinary();
        return writeWith(w.Get(), poly, file);
    }
    case MeshFormat::Obj: {
        vtkNew<vtkOBJWriter> w;
        return writeWith(w.Get(), poly, file);
    }
    case MeshFormat::Stl: {
        vtkNew<vtkSTLWriter> w;
        w->SetFileTypeToBinary();
        return writeWith(w.Get(), poly, file);
    }
    }
    return false;
}

// The file's bytes in memory, for a target that is a device or a pipe: an anonymous memory file VTK writes by
// its /proc name, or for PLY, whose writer appends ".ply" to such a name, its own output string.
bool writeToMemory(vtkPolyData* poly, MeshFormat format, std::string& bytes)
{
    if (format == MeshFormat::Ply) {
        vtkNew<vtkPLYWriter> w;
        w->SetFileTypeToBinary();
        w->WriteToOutputStringOn();
        w->SetInputData(poly);
        const bool ok = w->Write() == 1 && w->GetErrorCode() == 0;
        bytes = w->GetOutputString();
        return ok;
    }
    const int fd = ::memfd_create("metavol-mesh", 0);
    if (fd < 0)
        return false;
    const std::string file = "/proc/self/fd/" + std::to_string(fd);
    const bool ok = writeFormat(poly, file, format);
    if (ok)
        bytes = readWholeFile(file, UINT64_MAX, "a mesh");
    ::close(fd);
    return ok;
}

// The mesh as polydata, refused with IoError naming target when its sizes or indices are out of range.
vtkSmartPointer<vtkPolyData> validPolyData(const TriangleMesh& mesh, const std::string& target)
{
    if (!mesh.isValid())
        throw IoError("cannot write " + target + ": the mesh is malformed (sizes or indices out of range)");
    return toPolyData(mesh);
}

// VTK's writer for the format into file, a regular file standing in for target, which the error names.
void writeInto(vtkPolyData* poly, const std::string& file, MeshFormat format, const std::string& target)
{
    if (!writeFormat(poly, file, format))
        throw IoError("cannot write " + target + ": VTK's " + std::string(extensionOf(format)) +
                      " writer failed (the disk may be full or the folder not writable)");
}

} // namespace

MeshFormat meshFormatOf(const std::string& path)
{
    const std::string ext = lowerExtension(path);
    if (ext == ".vtp")
        return MeshFormat::Vtp;
    if (ext == ".ply")
        return MeshFormat::Ply;
    if (ext == ".obj")
        return MeshFormat::Obj;
    if (ext == ".stl")
        return MeshFormat::Stl;
    throw InputError(path + ": unknown mesh format '" + ext + "': the file must end in .vtp, .ply, .obj or .stl");
}

const char* extensionOf(MeshFormat format)
{
    switch (format) {
    case MeshFormat::Vtp: return ".vtp";
    case MeshFormat::Ply: return ".ply";
    case MeshFormat::Obj: return ".obj";
    case MeshFormat::Stl: return ".stl";
    }
    return "";
}

void writeMesh(const TriangleMesh& mesh, const std::string& path, MeshFormat format)
{
    const vtkSmartPointer<vtkPolyData> poly = validPolyData(mesh, path);
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        // A device or a pipe (/dev/stdout, /dev/full) cannot be renamed over: VTK writes into an anonymous file
        // in memory, whose bytes then go in place, so that an error names its reason.
        if (S_ISDIR(st.st_mode))
            throw IoError("cannot write " + path + ": it is a directory");
        std::string bytes;
        if (!writeToMemory(poly, format, bytes))
            throw IoError("cannot write " + path + ": VTK's " + std::string(extensionOf(format)) + " writer failed");
        writeFileAtomically(path, bytes);
        return;
    }
    // VTK writes straight into a temporary beside the target, which is then renamed: the bytes are written
    // once, and neither $TMPDIR nor memory holds a second copy.
    TempFile tmp(path);
    writeInto(poly, tmp.path(), format, path);
    tmp.commit();
}

void writeMesh(const TriangleMesh& mesh, const std::string& path)
{
    writeMesh(mesh, path, meshFormatOf(path));
}

FileToWrite meshFile(const TriangleMesh& mesh, const std::string& target, MeshFormat format)
{
    FileToWrite f;
    f.target = target;
    f.write = [&mesh, target, format](const std::string& file) {
        if (file == target)
            writeMesh(mesh, target, format); // a device, written in place
        else
            writeInto(validPolyData(mesh, target), file, format, target);
    };
    return f;
}

TriangleMesh readMesh(const std::string& path)
{
    const MeshFormat format = meshFormatOf(path);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw InputError(path + ": no such file");
    vtkSmartPointer<vtkPolyData> poly;
    auto run = [&](auto* reader) {
        vtkNew<ErrorObserver> errors;
        reader->AddObserver(vtkCommand::ErrorEvent, errors);
        reader->SetFileName(path.c_str());
        reader->Update();
        if (reader->GetErrorCode() != 0 || errors->failed)
            throw InputError(path + ": VTK's reader failed" + (errors->message.empty() ? "" : ": " + errors->message));
        poly = reader->GetOutput();
    };
    switch (format) {
    case MeshFormat::Vtp: {
        vtkNew<vtkXMLPolyDataReader> r;
        run(r.Get());
        break;
    }
    case MeshFormat::Ply: {
        vtkNew<vtkPLYReader> r;
        run(r.Get());
        break;
    }
    case MeshFormat::Obj: {
        vtkNew<vtkOBJReader> r;
        run(r.Get());
        break;
    }
    case MeshFormat::Stl: {
        vtkNew<vtkSTLReader> r;
        r->MergingOn();
        run(r.Get());
        break;
    }
    }
    try {
        return toTriangleMesh(poly);
    } catch (const IoError& e) {
        throw InputError(path + ": " + e.what());
    }
}

} // namespace mv
