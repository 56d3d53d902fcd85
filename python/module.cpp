// The metavol module: MetaVol's engine over NumPy arrays (docs/python.md).
#include "bindings.h"

#include "error.h"

namespace py = pybind11;

namespace mv::python {

void translateErrors()
{
    // BudgetRefused is an InputError that the command line ends with 1: a valid request past a budget.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const BudgetRefused& e) {
            PyErr_SetString(PyExc_RuntimeError, e.what());
        } catch (const InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const Interrupted& e) {
            PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
        } catch (const IoError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        } catch (const BudgetExhausted& e) {
            PyErr_SetString(PyExc_RuntimeError, e.what());
        }
    });
}

} // namespace mv::python

PYBIND11_MODULE(metavol, m)
{
    m.doc() = "Volume-preserving metaball liquids (Tong, Kaneda and Yamashita 2002): scenes, volumes, graphs, "
              "meshes and preserved animations over NumPy arrays.";
    m.attr("__version__") = METAVOL_VERSION;
    mv::python::translateErrors();
    mv::python::bindScene(m);
    mv::python::bindVolume(m);
    mv::python::bindGraph(m);
    mv::python::bindMesh(m);
    mv::python::bindAnimate(m);
}
