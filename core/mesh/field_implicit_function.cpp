#include "mesh/internal/field_implicit_function.h"

#include <vtkObjectFactory.h>

namespace mv {

vtkStandardNewMacro(FieldImplicitFunction);

double FieldImplicitFunction::EvaluateFunction(double x[3])
{
    return -field_->value(Vec3(x[0], x[1], x[2]));
}

void FieldImplicitFunction::EvaluateGradient(double x[3], double g[3])
{
    const FieldSample s = field_->sample(Vec3(x[0], x[1], x[2]));
    for (int a = 0; a < 3; ++a)
        g[a] = -s.gradient[a];
}

} // namespace mv
