#pragma once
#include "field/kernel.h"

namespace mv {

// The bundled kernels, one file each; kernel_registry.cpp lists them by name.
const Kernel& murakamiKernel();
const Kernel& wyvillKernel();
const Kernel& nishimuraKernel();
const Kernel& blenderKernel();

} // namespace mv
