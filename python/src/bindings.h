// The parts of the _skinsim module, one file each, and what they share.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "skinsim/core/sim_time.h"

namespace skinsim::python {

// skinsim.Simulation's engine (bind_simulation.cpp).
void bind_simulation(pybind11::module_& m);
// cspace, receiver, study, traces (bind_tools.cpp).
void bind_tools(pybind11::module_& m);

// A time argument in seconds: finite and >= 0 (InputError naming `what` otherwise); beyond
// what SimTime holds it is SimTime::max().
SimTime time_arg(double t_s, const char* what);

// Raises the pending Python exception (KeyboardInterrupt after Ctrl-C) in a long call:
// takes the GIL for the check. Call with the GIL released.
void check_python_signals();

}  // namespace skinsim::python
