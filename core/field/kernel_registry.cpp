#include "error.h"
#include "field/kernels.h"

#include <array>
#include <functional>

namespace mv {

namespace {

// The one list of kernels; a new kernel adds its accessor here.
const std::array<const Kernel* (*)(), 4> kKernels = {
    [] { return &murakamiKernel(); },
    [] { return &wyvillKernel(); },
    [] { return &nishimuraKernel(); },
    [] { return &blenderKernel(); },
};

} // namespace

double Kernel::radiusAtLevel(double level) const
{
    double lo = 0, hi = 1;
    for (int i = 0; i < 200 && hi - lo > 1e-17; ++i) {
        const double mid = 0.5 * (lo + hi);
        (value(mid) > level ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

const Kernel* findKernel(const std::string& name)
{
    for (auto get : kKernels)
        if (name == get()->name())
            return get();
    return nullptr;
}

const Kernel& kernelByName(const std::string& name)
{
    if (const Kernel* k = findKernel(name))
        return *k;
    throw InputError("unknown kernel \"" + name + "\" (known: " + kernelNames() + ")");
}

std::vector<std::string> kernelNameList()
{
    std::vector<std::string> names;
    names.reserve(kKernels.size());
    for (auto get : kKernels)
        names.emplace_back(get()->name());
    return names;
}

std::string kernelNames()
{
    std::string names;
    for (const std::string& name : kernelNameList())
        names += (names.empty() ? "" : ", ") + name;
    return names;
}

} // namespace mv
