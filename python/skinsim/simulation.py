"""skinsim.Simulation: one co-simulation run, run whole or step by step (docs/python.md)."""

import json
import os
import tempfile
import types
from collections import namedtuple

from . import _skinsim
from ._args import set_list, source, table

StepResult = namedtuple("StepResult", "found t owner event")
StepResult.__doc__ = """What Simulation.step() ran: found False when the run ended (or
reached `until`) first; t in seconds; the event's owner ("planner") and name."""


class Probe(types.SimpleNamespace):
    """What a probe on the bench sees at one instant (Simulation.probe()): t (s); the true
    arm (theta1_rad, theta2_rad, omega1_rad_s, omega2_rad_s, torque1_Nm, torque2_Nm, at arm_t);
    the PUMA's report (reported1_rad, reported2_rad); the command register (cmd1_count,
    cmd2_count); the planner's mode; leg; clearance_m; select_byte, mux_address; modules
    (structured array: analog_out_v, settled_analog_out_v, digital_out per module); pairs
    (structured array: module, pair, samples, t_s, code, settled_code, sampled_v, sensing:
    each pair's last ADC sample, code -1 before its first); timing (dict: planner_steps,
    planner_overruns, planner_busy, polls, samples, last/max poll and planner response in s,
    max_error_counts)."""


class Simulation:
    """One co-simulation run of a scenario.

    scenario: a scenario file (path) or a dict of sections (the YAML tree); set: --set
    overrides as a dict {"key.path": value} or a list of "key.path=value" strings; out: the
    output folder (the folder `skinsim run -o` writes; None: a temporary one without plots,
    removed with this object, so that signals() works; traces=False: none at all); force, plots: as
    `skinsim run --force`, without `--no-plot`; shuffle: --shuffle SEED; held_reference:
    --held-reference; max_output_gb, max_events: the run's guards.

    Bad input raises skinsim.InputError with the command line's message.
    """

    def __init__(self, scenario, set=None, *, out=None, force=False, plots=True, traces=True,
                 shuffle=None, held_reference=False, max_output_gb=2.0, max_events=1e9):
        text, is_text = source(scenario)
        self._tmp = None
        self._traces = bool(traces)
        self._started = False
        self._summary = None
        self._out = None if out is None else os.fspath(out)
        if out is not None and not traces:
            raise ValueError("out: a run with traces=False writes no folder")
        self._sim = _skinsim.Simulation(text, is_text, set_list(set), self._out, bool(force),
                                        bool(plots), shuffle, bool(held_reference),
                                        float(max_output_gb), float(max_events))

    # --- state ---
    @property
    def now(self):
        """Simulated time, s."""
        return self._sim.now

    @property
    def max_time(self):
        """sim.max_time, s."""
        return self._sim.max_time

    @property
    def over(self):
        """The run has ended (host done, sim.max_time, contact or failure)."""
        return self._sim.over

    @property
    def finished(self):
        return self._sim.finished

    @property
    def out(self):
        """The output folder (after finish(): the committed one), or None."""
        return self._out

    @property
    def summary(self):
        """summary.json's content, after finish()."""
        return self._summary

    def scenario(self, initial=False):
        """The effective scenario as YAML text: as it is now (with the changes made between
        steps), or as the run started (initial=True)."""
        return self._sim.scenario_yaml(bool(initial))

    def edits(self):
        """The changes made between steps: [(t, ["key=value", ...]), ...]."""
        return self._sim.edits()

    # --- running ---
    def _start(self):
        if self._started:
            return
        if self._out is None and self._traces:
            self._tmp = tempfile.TemporaryDirectory(prefix="skinsim-")
            self._out = os.path.join(self._tmp.name, "run")
            self._sim.set_output(self._out, False, False)
        self._started = True

    def advance_to(self, t):
        """Runs every event due at or before t (s; at most sim.max_time). Returns now."""
        self._start()
        return self._sim.advance_to(t)

    def step(self, kind=None, until=None):
        """Runs events until one of `kind` has run: an owner ("planner", "senscon", "puma",
        "servo", "host", "recorder", "faults") or an event name ("planner.step"; see
        skinsim.event_kinds()); None: the next event. At most up to `until` (s)."""
        self._start()
        return StepResult(*self._sim.step("" if kind is None else kind, until))

    def probe(self):
        """What a probe on the bench sees now (Probe). Looking changes nothing in the run."""
        self._start()
        return Probe(**self._sim.probe())

    def set(self, sets):
        """Changes keys between steps, as --set overrides: world.*, host.targets, faults
        (appended, opening at or after now) and expect.*; checked like the command line's
        --set on the scenario as it is now. All or nothing."""
        self._start()
        self._sim.set(set_list(sets))

    def finish(self, run_to_end=True):
        """Ends the run (to its end, or now with run_to_end=False) and writes the outputs.
        Returns summary.json's content (a dict); raises when the run failed."""
        if self._summary is None:
            self._start()
            r = self._sim.finish(bool(run_to_end))
            self._summary = json.loads(r["summary_json"])
            if r["out"]:
                self._out = r["out"]
        return self._summary

    def run(self, out=None, *, force=False, plots=True):
        """The whole run into `out` (the folder `skinsim run -o` writes), or the folder given
        at construction (None: a temporary one). Returns summary.json's content."""
        if out is not None:
            if self._started:
                raise _skinsim.InputError("the output folder is chosen before the run's first step")
            self._sim.set_output(os.fspath(out), bool(force), bool(plots))
            self._out = os.fspath(out)
        return self.finish(True)

    # --- outputs ---
    def _file(self, name):
        if self._summary is None:
            raise _skinsim.InputError(f"{name}: the traces are read after finish()")
        if self._out is None:
            raise _skinsim.InputError(f"{name}: this run wrote no traces (traces=False)")
        return os.path.join(self._out, name)

    def signals(self, as_frame=None):
        """signals.csv: a numpy structured array (a pandas DataFrame when pandas is installed,
        or as_frame=True)."""
        return table(_skinsim.read_trace(self._file("signals.csv")), as_frame)

    def adc_samples(self, as_frame=None):
        """adc_samples.csv (every ADC sample), like signals()."""
        return table(_skinsim.read_trace(self._file("adc_samples.csv")), as_frame)

    def planner(self, as_frame=None):
        """planner.csv (the planner steps that changed something), like signals()."""
        return table(_skinsim.read_trace(self._file("planner.csv")), as_frame)

    def trace_hash(self):
        """The traces' SHA-256, as summary.json's trace_sha256 and `skinsim trace hash`."""
        return _skinsim.trace_hash(os.path.dirname(self._file("summary.json")) or ".")

    def timing_monitors(self):
        """The timing monitors of docs/timing.md over the finished run's traces (a dict of
        measurements: count, worst, best, evidence)."""
        self._file("trace.events")
        return self._sim.timing_monitors()

    def close(self):
        """Removes the temporary output folder, if this run made one."""
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def __repr__(self):
        state = "finished" if self.finished else f"t={self.now:g} s"
        return f"<skinsim.Simulation {state}>"
