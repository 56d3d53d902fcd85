#include "bench/baselines/vtk_pipeline_volume.h"

#include "mesh/internal/field_implicit_function.h"
#include "mesh/sample_grid.h"
#include "wall_clock.h"

#include <vtkFlyingEdges3D.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSampleFunction.h>

#include <chrono>

namespace mv {

VtkPipelineVolume vtkPipelineVolume(const Field& field, int resolution)
{
    const auto start = Clock::now();
    SampleGridOptions options;
    options.resolution = resolution;
    const SampleGrid grid = sampleGrid(field.bounds(), options);
    const Box box = grid.box();

    vtkNew<FieldImplicitFunction> function;
    function->setField(&field);
    vtkNew<vtkSampleFunction> sample;
    sample->SetImplicitFunction(function);
    sample->SetModelBounds(box.lo.x(), box.hi.x(), box.lo.y(), box.hi.y(), box.lo.z(), box.hi.z());
    sample->SetSampleDimensions(grid.cells[0] + 1, grid.cells[1] + 1, grid.cells[2] + 1);
    sample->SetOutputScalarTypeToDouble();
    sample->ComputeNormalsOff();
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputConnection(sample->GetOutputPort());
    contour->SetValue(0, 0.0);
    contour->ComputeNormalsOff();
    contour->ComputeGradientsOff();
    contour->ComputeScalarsOff();
    contour->Update();

    VtkPipelineVolume r;
    r.triangles = uint64_t(contour->GetOutput()->GetNumberOfPolys());
    // vtkMassProperties refuses an empty input with an error message; an empty surface encloses nothing.
    if (r.triangles > 0) {
        vtkNew<vtkMassProperties> mass;
        mass->SetInputConnection(contour->GetOutputPort());
        mass->Update();
        r.volume = mass->GetVolume();
    }
    r.evaluations = grid.samples();
    r.cellEdge = grid.cellEdge;
    r.seconds = secondsSince(start);
    return r;
}

} // namespace mv
