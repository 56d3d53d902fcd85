#pragma once
// Internal to the mesh module (it includes VTK): included by core/mesh/*.cpp only, never by a public header.
#include "field/field.h"

#include <vtkImplicitFunction.h>

namespace mv {

// -F as a vtkImplicitFunction: VTK's inside is negative, the paper's liquid is F > 0. vtkSampleFunction calls
// it from several threads at once; it only reads the Field, which is immutable, so it is thread safe.
class FieldImplicitFunction : public vtkImplicitFunction {
public:
    static FieldImplicitFunction* New();
    vtkTypeMacro(FieldImplicitFunction, vtkImplicitFunction)

        // The field must outlive every use of this function.
        void setField(const Field* field)
    {
        field_ = field;
    }

    using vtkImplicitFunction::EvaluateFunction;
    double EvaluateFunction(double x[3]) override;
    void EvaluateGradient(double x[3], double g[3]) override;

protected:
    FieldImplicitFunction() = default;

private:
    const Field* field_ = nullptr;
};

} // namespace mv
