// skinsim.Simulation's engine: skinsim::Simulation behind a guard that refuses concurrent
// use (its calls run without the GIL), with times in seconds and probes as dicts of numpy
// arrays. Long calls release the GIL and look for Ctrl-C between 1 s chunks of simulated
// time (which changes no result: chunks only note the time, cosim_session.h).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <optional>

#include "bindings.h"
#include "skinsim/core/error.h"
#include "skinsim/core/invariant.h"
#include "skinsim/scenario/load.h"
#include "skinsim/simulation/simulation.h"
#include "skinsim/traces/json_io.h"

namespace py = pybind11;

namespace skinsim::python {

namespace {

struct ModuleRow {
  double analog_out_v, settled_analog_out_v;
  bool digital_out;
};
struct PairRow {
  std::int32_t module, pair;
  std::int64_t samples;
  double t_s;
  std::int32_t code, settled_code;
  double sampled_v;
  bool sensing;
};

}  // namespace

SimTime time_arg(double t_s, const char* what) {
  if (!std::isfinite(t_s))
    throw InputError(std::string(what) + ": expected a finite time in seconds, got " +
                     std::to_string(t_s));
  if (t_s < 0)
    throw InputError(std::string(what) + ": expected a time >= 0 s, got " + std::to_string(t_s));
  if (t_s >= 9.2e9) return SimTime::max();  // beyond int64 ns (292 years)
  return SimTime::from_seconds(t_s);
}

void check_python_signals() {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

namespace {

// One Simulation and the flag that keeps two threads out of it.
class PySimulation {
 public:
  PySimulation(const std::string& source, bool is_text, const std::vector<std::string>& sets,
               const SimulationOptions& options) {
    if (is_text) {
      const scenario::LoadResult r = scenario::load_scenario_from_string(source, "<scenario>");
      if (!r.ok()) throw InputError(scenario::format(r.diagnostics));
      sim_ = std::make_unique<Simulation>(r.scenario, sets, options);
    } else {
      sim_ = std::make_unique<Simulation>(std::filesystem::path(source), sets, options);
    }
  }

  // Runs f(sim) with the GIL released and the object marked busy.
  template <class F>
  auto call(F&& f) {
    Busy busy(busy_);
    py::gil_scoped_release release;
    return f(*sim_);
  }
  // The same, with the GIL held (quick calls).
  template <class F>
  auto peek(F&& f) {
    Busy busy(busy_);
    return f(*sim_);
  }

 private:
  struct Busy {
    std::atomic<bool>& flag;
    explicit Busy(std::atomic<bool>& f) : flag(f) {
      if (flag.exchange(true))
        throw std::runtime_error("this Simulation is in use by another thread");
    }
    ~Busy() { flag = false; }
  };
  std::unique_ptr<Simulation> sim_;
  std::atomic<bool> busy_{false};
};

py::dict probe_dict(const scheduler::CosimProbe& p, int pairs_per_module) {
  py::dict d;
  d["t"] = p.time.seconds();
  d["leg"] = p.leg;
  d["arm_t"] = p.arm_time.seconds();
  d["theta1_rad"] = p.theta1_rad;
  d["theta2_rad"] = p.theta2_rad;
  d["omega1_rad_s"] = p.omega1_rad_s;
  d["omega2_rad_s"] = p.omega2_rad_s;
  d["torque1_Nm"] = p.torque1_nm;
  d["torque2_Nm"] = p.torque2_nm;
  d["reported1_rad"] = p.reported1_rad;
  d["reported2_rad"] = p.reported2_rad;
  d["cmd1_count"] = p.cmd1_count;
  d["cmd2_count"] = p.cmd2_count;
  d["mode"] = p.mode;
  d["clearance_m"] = p.clearance_m;
  d["select_byte"] = p.select_byte;
  d["mux_address"] = p.mux_address;
  py::array_t<ModuleRow> modules(static_cast<py::ssize_t>(p.modules.size()));
  auto mm = modules.mutable_unchecked<1>();
  for (std::size_t i = 0; i < p.modules.size(); ++i)
    mm(static_cast<py::ssize_t>(i)) = {p.modules[i].analog_out_v, p.modules[i].settled_analog_out_v,
                                       p.modules[i].digital_out};
  d["modules"] = modules;
  py::array_t<PairRow> pairs(static_cast<py::ssize_t>(p.pairs.size()));
  auto pp = pairs.mutable_unchecked<1>();
  const int per = pairs_per_module > 0 ? pairs_per_module : 1;
  for (std::size_t i = 0; i < p.pairs.size(); ++i) {
    const scheduler::PairProbe& s = p.pairs[i];
    const int k = static_cast<int>(i);
    pp(static_cast<py::ssize_t>(i)) = {k / per, k % per,        s.samples,   s.time.seconds(),
                                       s.code,  s.settled_code, s.sampled_v, s.sensing};
  }
  d["pairs"] = pairs;
  py::dict t;
  t["planner_steps"] = p.planner_steps;
  t["planner_overruns"] = p.planner_overruns;
  t["planner_busy"] = p.planner_busy;
  t["polls"] = p.polls;
  t["samples"] = p.samples;
  t["last_poll_s"] = p.last_poll_time.seconds();
  t["max_poll_s"] = p.max_poll_time.seconds();
  t["last_planner_response_s"] = p.last_planner_response.seconds();
  t["max_planner_response_s"] = p.max_planner_response.seconds();
  t["max_error_counts"] = p.max_error_counts;
  d["timing"] = t;
  return d;
}

py::dict measurement_dict(const scheduler::timing::Measurement& m) {
  py::dict d;
  d["quantity"] = m.quantity;
  d["unit"] = m.unit;
  d["count"] = m.count;
  d["worst"] = m.worst;
  d["best"] = m.best;
  d["worst_at_s"] = m.worst_at.seconds();
  d["evidence"] = m.evidence;
  return d;
}

// What finish() left: the summary as JSON text (the Python side parses it), the folder.
py::dict result_dict(const SimulationResult& r) {
  if (r.failed()) {
    const auto& st = r.run.status;
    const std::string what = "the run failed at t=" + std::to_string(st.time.seconds()) + " s in " +
                             st.component + ": " + st.message;
    if (st.error_kind == scheduler::RunStatus::kInputError) throw InputError(what);
    if (st.error_kind == scheduler::RunStatus::kNumericalError)
      throw NumericalError(st.component, st.time.seconds(), st.message);
    throw InternalError(what);
  }
  py::dict d;
  d["summary_json"] = traces::json_text(r.summary);
  d["out"] = r.out.string();
  return d;
}

// Advances in chunks of at most 1 s simulated, looking for Ctrl-C between them.
void advance_checked(Simulation& s, SimTime t) {
  while (!s.over() && s.now() < std::min(t, s.max_time())) {
    const SimTime chunk = std::min(t, SimTime::ns(s.now().count_ns() + 1'000'000'000));
    s.advance_to(chunk);
    if (chunk < t) check_python_signals();
  }
}

}  // namespace

void bind_simulation(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(ModuleRow, analog_out_v, settled_analog_out_v, digital_out);
  PYBIND11_NUMPY_DTYPE(PairRow, module, pair, samples, t_s, code, settled_code, sampled_v, sensing);
  py::class_<PySimulation>(m, "Simulation")
      .def(py::init([](const std::string& source, bool is_text,
                       const std::vector<std::string>& sets, const std::optional<std::string>& out,
                       bool force, bool plots, std::optional<std::int64_t> shuffle,
                       bool held_reference, double max_output_gb, double max_events) {
             SimulationOptions o;
             if (out) o.out = *out;
             o.force = force;
             o.plots = plots;
             o.viewer = plots;  // viewer.html with the plots (a temporary folder has neither)
             if (shuffle) {
               if (*shuffle < 0) throw InputError("shuffle: expected a seed >= 0");
               o.cosim.shuffle_seed = static_cast<std::uint64_t>(*shuffle);
             }
             o.cosim.held_reference = held_reference;
             if (!(max_output_gb > 0) || !(max_events > 0) || !std::isfinite(max_output_gb) ||
                 !std::isfinite(max_events))
               throw InputError("max_output_gb, max_events: expected finite numbers > 0");
             o.cosim.max_output_bytes = max_output_gb * 1e9;
             o.cosim.max_events = max_events;
             py::gil_scoped_release release;  // the compile may take seconds
             return std::make_unique<PySimulation>(source, is_text, sets, o);
           }),
           py::arg("source"), py::arg("is_text"), py::arg("sets"), py::arg("out"), py::arg("force"),
           py::arg("plots"), py::arg("shuffle"), py::arg("held_reference"),
           py::arg("max_output_gb"), py::arg("max_events"))
      .def("set_output",
           [](PySimulation& p, const std::optional<std::string>& out, bool force, bool plots) {
             p.peek([&](Simulation& s) {
               std::optional<std::filesystem::path> path;
               if (out) path = *out;
               s.set_output(path, force, plots, plots);
               return 0;
             });
           })
      .def_property_readonly(
          "now",
          [](PySimulation& p) { return p.peek([](Simulation& s) { return s.now().seconds(); }); })
      .def_property_readonly("max_time",
                             [](PySimulation& p) {
                               return p.peek([](Simulation& s) { return s.max_time().seconds(); });
                             })
      .def_property_readonly(
          "over", [](PySimulation& p) { return p.peek([](Simulation& s) { return s.over(); }); })
      .def_property_readonly(
          "finished",
          [](PySimulation& p) { return p.peek([](Simulation& s) { return s.finished(); }); })
      .def("advance_to",
           [](PySimulation& p, double t_s) {
             const SimTime t = time_arg(t_s, "advance_to(t)");
             return p.call([&](Simulation& s) {
               if (s.finished()) throw InputError("advance_to: the run is finished");
               advance_checked(s, t);
               return s.now().seconds();
             });
           })
      .def("step",
           [](PySimulation& p, const std::string& kind, std::optional<double> limit_s) {
             const SimTime limit = limit_s ? time_arg(*limit_s, "step(until)") : SimTime::max();
             const scheduler::StepResult r = p.call([&](Simulation& s) {
               if (s.finished()) throw InputError("step: the run is finished");
               for (;;) {  // 1 s at a time, looking for Ctrl-C in between
                 const SimTime chunk =
                     std::min(limit, SimTime::ns(s.now().count_ns() + 1'000'000'000));
                 scheduler::StepResult got = s.step(kind, chunk);
                 if (got.found || s.over() || chunk >= limit || s.now() >= s.max_time()) return got;
                 check_python_signals();
               }
             });
             return py::make_tuple(r.found, r.time.seconds(), r.owner, r.event);
           })
      .def("probe",
           [](PySimulation& p) {
             return p.peek([](Simulation& s) {
               return probe_dict(s.probe(), s.scenario().hardware.layout.pairs_per_module);
             });
           })
      .def("set",
           [](PySimulation& p, const std::vector<std::string>& sets) {
             p.call([&](Simulation& s) {
               s.set(sets);
               return 0;
             });
           })
      .def("finish",
           [](PySimulation& p, bool run_to_end) {
             const SimulationResult& r = p.call([&](Simulation& s) -> const SimulationResult& {
               if (run_to_end) advance_checked(s, SimTime::max());
               return s.finish(run_to_end);
             });
             return result_dict(r);
           })
      .def("scenario_yaml",
           [](PySimulation& p, bool initial) {
             return p.peek([&](Simulation& s) {
               return scenario::to_yaml(initial ? s.initial_scenario() : s.scenario());
             });
           })
      .def("edits",
           [](PySimulation& p) {
             return p.peek([](Simulation& s) {
               py::list l;
               for (const auto& e : s.edits()) l.append(py::make_tuple(e.time.seconds(), e.sets));
               return l;
             });
           })
      .def("staging",
           [](PySimulation& p) {
             return p.peek([](Simulation& s) { return s.staging().string(); });
           })
      .def("timing_monitors", [](PySimulation& p) {
        return p.peek([](Simulation& s) {
          const scheduler::timing::MonitorResult r = s.timing_monitors();
          py::dict d;
          d["planner_response"] = measurement_dict(r.planner_response);
          d["poll_duration"] = measurement_dict(r.poll_duration);
          d["data_age_oldest"] = measurement_dict(r.data_age_oldest);
          d["data_age_newest"] = measurement_dict(r.data_age_newest);
          d["reaction"] = measurement_dict(r.reaction);
          d["settling_error"] = measurement_dict(r.settling_error);
          d["tracking_error"] = measurement_dict(r.tracking_error);
          d["overruns"] = measurement_dict(r.overruns);
          return d;
        });
      });
  m.def("event_kinds", [] { return scheduler::cosim_event_kinds(); });
}

}  // namespace skinsim::python
