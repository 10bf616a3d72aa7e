// The compiled part of the `skinsim` Python package (skinsim._skinsim): the library's errors
// as Python exceptions, then the bindings of bind_simulation.cpp and bind_tools.cpp. The
// Python side (python/skinsim/__init__.py) turns what these return into numpy arrays,
// DataFrames and objects.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/core/invariant.h"

namespace py = pybind11;

PYBIND11_MODULE(_skinsim, m) {
  m.doc() = "skinsim's C++ library (use the skinsim package, not this module)";
  // Bad input: a ValueError, so that `except ValueError` also catches it.
  static py::exception<skinsim::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<skinsim::NumericalError> numerical_error(m, "NumericalError",
                                                                PyExc_ArithmeticError);
  static py::exception<skinsim::InternalError> internal_error(m, "InternalError",
                                                              PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const skinsim::InputError& e) {
      input_error(e.what());
    } catch (const skinsim::NumericalError& e) {
      numerical_error(e.what());
    } catch (const skinsim::InternalError& e) {
      internal_error(e.what());
    } catch (const skinsim::Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
  skinsim::python::bind_simulation(m);
  skinsim::python::bind_tools(m);
}
