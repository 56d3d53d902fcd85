#include "ui/view/render_window_png.h"

#include "error.h"
#include "io/atomic_file.h"

#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

namespace mv::ui {

void writeRenderWindowPng(vtkRenderWindow* window, const std::string& path)
{
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->WriteToMemoryOn();
    writer->Write();
    vtkUnsignedCharArray* bytes = writer->GetResult();
    if (!bytes || bytes->GetNumberOfTuples() == 0)
        throw IoError(path + ": PNG encoding failed");
    writeFileAtomically(
        path, std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)), size_t(bytes->GetNumberOfTuples())));
}

} // namespace mv::ui
