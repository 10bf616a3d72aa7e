// The other things `skinsim` does, for Python: the C-space map, the receiver bench, a
// parameter study, and reading and hashing trace files. Thin: each calls the library
// function the command line calls and returns numbers as numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "skinsim/core/error.h"
#include "skinsim/hardware_models/receiver_bench.h"
#include "skinsim/hardware_models/receiver_fields.h"
#include "skinsim/models/cspace.h"
#include "skinsim/models/world.h"
#include "skinsim/scenario/load.h"
#include "skinsim/sweep/runner.h"
#include "skinsim/sweep/study.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/signal_trace.h"

#ifndef SKINSIM_VERSION
#define SKINSIM_VERSION "unknown"
#endif

namespace py = pybind11;

namespace skinsim::python {

namespace {

// A scenario from a file, or from YAML text (a Python dict dumped as JSON), with sets.
scenario::Scenario load(const std::string& source, bool is_text,
                        const std::vector<std::string>& sets) {
  if (!is_text) return scenario::load_scenario_or_throw(source, sets);
  const scenario::LoadResult r = scenario::load_scenario_from_string(source, "<scenario>", sets);
  if (!r.ok()) throw InputError(scenario::format(r.diagnostics));
  return r.scenario;
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// A trace file's columns: (name, "int" | "real" | "text", values).
py::list read_trace(const std::string& file) {
  const traces::SignalTrace t = [&] {
    py::gil_scoped_release release;
    return traces::read_signal_trace(file);
  }();
  py::list out;
  for (const traces::SignalColumn& c : t.columns) {
    switch (c.type) {
      case traces::ColumnType::kInt:
        out.append(py::make_tuple(c.name, "int", array_of(c.ints)));
        break;
      case traces::ColumnType::kReal:
        out.append(py::make_tuple(c.name, "real", array_of(c.reals)));
        break;
      case traces::ColumnType::kText:
        out.append(py::make_tuple(c.name, "text", py::cast(c.texts)));
        break;
    }
  }
  return out;
}

py::dict cspace(const std::string& source, bool is_text, const std::vector<std::string>& sets,
                double step_deg, bool joint_range, int threads) {
  const scenario::Scenario s = load(source, is_text, sets);
  if (!(step_deg >= 0.1 && step_deg <= 90.0))
    throw InputError("step_deg must be in [0.1, 90] deg, got " + traces::format_double(step_deg));
  if (threads < 1 || threads > 64) throw InputError("threads must be in [1, 64]");
  const models::CspaceMap map = [&] {
    py::gil_scoped_release release;
    const models::World world(s.world, s.arm.geometry);
    const models::CspaceGrid grid = joint_range
                                        ? models::joint_range_grid(s.arm.geometry, step_deg)
                                        : models::CspaceGrid{-180, 180, -180, 180, step_deg};
    return models::compute_cspace(world, grid, threads);
  }();
  std::vector<double> t1(static_cast<std::size_t>(map.n1)), t2(static_cast<std::size_t>(map.n2));
  for (int i = 0; i < map.n1; ++i) t1[static_cast<std::size_t>(i)] = map.theta1_deg(i);
  for (int i = 0; i < map.n2; ++i) t2[static_cast<std::size_t>(i)] = map.theta2_deg(i);
  py::array_t<double> clearance({map.n2, map.n1});
  py::array_t<bool> in_limits({map.n2, map.n1});
  std::copy(map.clearance_m.begin(), map.clearance_m.end(), clearance.mutable_data());
  for (std::size_t k = 0; k < map.in_limits.size(); ++k)
    in_limits.mutable_data()[k] = map.in_limits[k] != 0;
  py::dict d;
  d["theta1_deg"] = array_of(t1);
  d["theta2_deg"] = array_of(t2);
  d["clearance_m"] = clearance;
  d["in_limits"] = in_limits;
  return d;
}

py::dict receiver(const std::optional<std::string>& source, bool is_text,
                  const std::vector<std::string>& sets,
                  const hardware_models::ReceiverBenchOptions& o) {
  hardware_models::HardwareParams hw;
  if (source)
    hw = load(*source, is_text, sets).hardware;
  else if (!sets.empty())
    throw InputError("receiver: set needs a scenario");
  std::vector<double> t, vout, v1, v2, vco;
  std::vector<bool> digital;
  const hardware_models::ReceiverBench bench = [&] {
    py::gil_scoped_release release;
    return hardware_models::run_receiver_bench(hw, o,
                                               [&](const hardware_models::ReceiverBenchRow& r) {
                                                 t.push_back(r.t_s);
                                                 vout.push_back(r.vout_v);
                                                 v1.push_back(r.v1_v);
                                                 v2.push_back(r.v2_v);
                                                 vco.push_back(r.vco_hz);
                                                 digital.push_back(r.digital);
                                               });
  }();
  py::array_t<bool> dig(static_cast<py::ssize_t>(digital.size()));
  for (std::size_t k = 0; k < digital.size(); ++k) dig.mutable_data()[k] = digital[k];
  py::dict cols;
  cols["time_s"] = array_of(t);
  cols["vout_V"] = array_of(vout);
  cols["v1_V"] = array_of(v1);
  cols["v2_V"] = array_of(v2);
  cols["vco_Hz"] = array_of(vco);
  cols["digital"] = dig;
  py::dict params;
  hardware_models::for_each_receiver_field(bench.calibration.params,
                                           [&](const char* name, double v) { params[name] = v; });
  py::dict derived;
  derived["digital_threshold_v1_rise_v"] =
      hardware_models::digital_threshold_v(bench.calibration.params);
  derived["lock_threshold_photocurrent_a"] = bench.calibration.lock_threshold_a;
  derived["nominal_photocurrent_a"] = bench.calibration.nominal_photocurrent_a;
  derived["settled_analog_out_v"] = bench.settled_analog_out_v;
  derived["foreign_pulses"] = bench.foreign_pulses;
  py::dict d;
  d["columns"] = cols;
  d["receiver"] = params;
  d["derived"] = derived;
  return d;
}

py::dict study(const std::string& file, const std::string& out, unsigned jobs, bool resume,
               bool force, bool plots, bool quiet) {
  const sweep::StudyRunResult r = [&] {
    py::gil_scoped_release release;
    const sweep::Study s = sweep::load_study_or_throw(file);
    sweep::RunnerOptions ro;
    ro.out_dir = out;
    ro.jobs = jobs;
    ro.resume = resume;
    ro.force = force;
    ro.quiet = quiet;
    ro.plots = plots;
    ro.software_version = SKINSIM_VERSION;
    ro.max_case_events = 1e9;  // the command line's default guards; no stall watch here
    ro.max_case_output_bytes = 2e9;
    return sweep::run_study(s, ro);
  }();
  py::dict d;
  d["cases"] = r.cases;
  d["computed"] = r.computed;
  d["resumed"] = r.resumed;
  d["study_hash"] = r.study_hash;
  d["results_sha256"] = r.results_sha256;
  return d;
}

}  // namespace

void bind_tools(py::module_& m) {
  m.def("read_trace", &read_trace, py::arg("file"));
  m.def(
      "trace_hash", [](const std::string& dir) { return traces::trace_sha256(dir); },
      py::arg("dir"));
  m.def("cspace", &cspace, py::arg("source"), py::arg("is_text"), py::arg("sets"),
        py::arg("step_deg"), py::arg("joint_range"), py::arg("threads"));
  m.def(
      "receiver",
      [](const std::optional<std::string>& source, bool is_text,
         const std::vector<std::string>& sets, int module, double pulse_a, double ambient_a,
         double ripple_a, double duration_s, double sample_period_s, const std::string& fidelity,
         double foreign_a, double foreign_hz, double foreign_delay_s, double foreign_width_s) {
        hardware_models::ReceiverBenchOptions o;
        o.module = module;
        o.pulse_a = pulse_a;
        o.ambient_a = ambient_a;
        o.ripple_a = ripple_a;
        o.duration_s = duration_s;
        o.sample_period_s = sample_period_s;
        if (fidelity != "circuit" && fidelity != "envelope")
          throw InputError("receiver: fidelity must be 'circuit' or 'envelope', got '" + fidelity +
                           "'");
        o.fidelity = hardware_models::parse_fidelity(fidelity);
        o.foreign_a = foreign_a;
        o.foreign_hz = foreign_hz;
        o.foreign_delay_s = foreign_delay_s;
        o.foreign_width_s = foreign_width_s;
        return receiver(source, is_text, sets, o);
      },
      py::arg("source"), py::arg("is_text"), py::arg("sets"), py::arg("module"),
      py::arg("pulse_photocurrent_a"), py::arg("ambient_a"), py::arg("ambient_ripple_a"),
      py::arg("duration_s"), py::arg("sample_period_s"), py::arg("fidelity"),
      py::arg("foreign_photocurrent_a"), py::arg("foreign_hz"), py::arg("foreign_delay_s"),
      py::arg("foreign_width_s"));
  m.def("study", &study, py::arg("file"), py::arg("out"), py::arg("jobs"), py::arg("resume"),
        py::arg("force"), py::arg("plots"), py::arg("quiet"));
  m.attr("__version__") = SKINSIM_VERSION;
}

}  // namespace skinsim::python
