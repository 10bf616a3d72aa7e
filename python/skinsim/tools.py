"""The other things `skinsim` does: the C-space map, the receiver bench, studies, traces."""

import os
from collections import namedtuple

from . import _skinsim
from ._args import csv_table, set_list, source, table


class CspaceMap(namedtuple("CspaceMap", "theta1_deg theta2_deg clearance_m in_limits")):
    """The true configuration space: clearance_m[i2, i1] (m, <= 0: collision) at
    (theta1_deg[i1], theta2_deg[i2]); in_limits[i2, i1] inside both joint limits."""

    @property
    def collides(self):
        return self.clearance_m <= 0


def cspace(scenario, set=None, *, step_deg=1.0, joint_range=False, threads=2):
    """`skinsim cspace`: the true C-space map of the scenario's world (models::compute_cspace)
    over -180..180 deg in both joints, or the joint limits only (joint_range=True)."""
    text, is_text = source(scenario)
    d = _skinsim.cspace(text, is_text, set_list(set), float(step_deg), bool(joint_range),
                        int(threads))
    return CspaceMap(d["theta1_deg"], d["theta2_deg"], d["clearance_m"], d["in_limits"])


def receiver(pulse_photocurrent_a, ambient_a, duration_s, sample_period_s, *, module=0,
             ambient_ripple_a=0.0, fidelity="circuit", scenario=None, set=None,
             foreign_photocurrent_a=0.0, foreign_hz=0.0, foreign_delay_s=0.0,
             foreign_width_s=-1.0, as_frame=None):
    """`skinsim receiver`: one module's receiver on a bench (hardware_models::
    run_receiver_bench). Returns (table, info): the waveforms (time_s, vout_V, v1_V, v2_V,
    vco_Hz, digital) and a dict with the calibrated receiver parameters and derived values."""
    text, is_text = (None, False) if scenario is None else source(scenario)
    d = _skinsim.receiver(text, is_text, set_list(set), int(module), float(pulse_photocurrent_a),
                          float(ambient_a), float(ambient_ripple_a), float(duration_s),
                          float(sample_period_s), str(fidelity), float(foreign_photocurrent_a),
                          float(foreign_hz), float(foreign_delay_s), float(foreign_width_s))
    cols = [(k, "real", v) for k, v in d["columns"].items()]
    return table(cols, as_frame), {"receiver": d["receiver"], "derived": d["derived"]}


def study(file, out, *, jobs=0, resume=False, force=False, plots=True, quiet=True,
          as_frame=None):
    """`skinsim study FILE -o OUT`: a parameter study on threads (sweep::run_study), without
    a stall watch. Returns (results, info): results.csv as a table, and the counts and
    hashes."""
    info = _skinsim.study(os.fspath(file), os.fspath(out), int(jobs), bool(resume), bool(force),
                          bool(plots), bool(quiet))
    return csv_table(os.path.join(os.fspath(out), "results.csv"), as_frame), info


def read_trace(file, as_frame=None):
    """A skinsim trace file (signals.csv, adc_samples.csv, planner.csv, results.csv) as a
    table."""
    return table(_skinsim.read_trace(os.fspath(file)), as_frame)


def trace_hash(folder):
    """`skinsim trace hash FOLDER`: the SHA-256 of a run's traces."""
    return _skinsim.trace_hash(os.fspath(folder))


def event_kinds():
    """The owners and event names Simulation.step() takes."""
    return list(_skinsim.event_kinds())
