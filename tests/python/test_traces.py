"""A Python run writes the command line's folder: the same traces (trace hash), the same
summary.json but for the wall time; a run stepped from Python (1 ms steps, events of a kind,
single events) gives the batch's traces byte for byte."""

import json
import os

import numpy as np
import skinsim
import pytest
from conftest import cli, cli_trace_hash

SHORT = {"sim.max_time": 4}
TRACES = [
    "signals.csv", "adc_samples.csv.gz", "planner.csv", "trace.events.gz", "digital.vcd.gz"
]


def read(path):
    with open(path, "rb") as f:
        return f.read()


def test_python_run_hash_equals_the_command_line(tmp_path, rectangle, skinsim_exe):
    cli(skinsim_exe, "run", rectangle, "-o", str(tmp_path / "cli"), "-q", "--no-plot",
        "--set", "sim.max_time=4")
    cli_hash = cli_trace_hash(skinsim_exe, tmp_path / "cli")
    sim = skinsim.Simulation(rectangle, set=SHORT, plots=False)
    summary = sim.run(out=tmp_path / "py", plots=False)
    assert summary["trace_sha256"] == cli_hash
    assert sim.trace_hash() == cli_hash
    with open(tmp_path / "cli" / "summary.json") as f:
        cli_summary = json.load(f)
    for s in (cli_summary, summary):
        s.pop("wall_time_s")
    assert summary == cli_summary
    for name in TRACES + ["scenario.yaml"]:
        assert read(tmp_path / "py" / name) == read(tmp_path / "cli" / name), name


def test_one_millisecond_steps_equal_the_batch(tmp_path, rectangle):
    batch = skinsim.Simulation(rectangle, set=SHORT, out=tmp_path / "batch", plots=False)
    batch.run()
    sim = skinsim.Simulation(rectangle, set=SHORT, out=tmp_path / "stepped", plots=False)
    k = 0
    while not sim.over:
        k += 1
        assert sim.advance_to(k * 1e-3) == pytest.approx(min(k * 1e-3, 4.0), abs=1e-12)
        sim.probe()  # looking changes nothing
    assert k == 4000
    sim.finish()
    assert sim.summary["trace_sha256"] == batch.summary["trace_sha256"]
    for name in TRACES:
        assert read(tmp_path / "stepped" / name) == read(tmp_path / "batch" / name), name


def test_steps_to_events_equal_the_batch(tmp_path, rectangle):
    short = {"sim.max_time": 1.0}
    batch = skinsim.Simulation(rectangle, set=short, plots=False)
    batch.run()
    sim = skinsim.Simulation(rectangle, set=short, plots=False)
    times = []
    while sim.now < 0.05:  # single events
        r = sim.step()
        assert r.found
        times.append(r.t)
    assert times == sorted(times)
    steps = []
    while sim.now < 0.5:
        r = sim.step("planner.step")
        assert r.found and r.event == "planner.step" and r.owner == "planner"
        steps.append(r.t)
    # The Planner's clock: every 1.6 ms (its phase and drift are 0 in the rectangle).
    assert np.allclose(np.diff(steps), 1.6e-3, atol=1e-9)
    r = sim.step("host.watchdog", until=0.6)
    assert r.found and r.owner == "host"
    sim.finish()
    assert sim.summary["trace_sha256"] == batch.summary["trace_sha256"]
    batch.close()
    sim.close()


def test_probe_reads_what_signals_csv_records(rectangle):
    with skinsim.Simulation(rectangle, set={"sim.max_time": 2}) as sim:
        probes = []
        for _ in range(30):
            assert sim.step("recorder.sample").found
            probes.append(sim.probe())
        sim.finish()
        sig = sim.signals(as_frame=False)
        assert sig.dtype.names[:3] == ("time_ns", "leg", "theta1_rad")
        for i, p in enumerate(probes):
            row = sig[i]
            assert row["time_ns"] == round(p.t * 1e9)
            assert row["theta1_rad"] == p.theta1_rad
            assert row["omega2_rad_s"] == p.omega2_rad_s
            assert row["reported2_rad"] == p.reported2_rad
            assert row["cmd1_count"] == p.cmd1_count
            assert row["mode"] == p.mode
            assert row["clearance_m"] == p.clearance_m
        samples = sim.adc_samples(as_frame=False)
        last = probes[-1]
        seen = samples[samples["time_ns"] <= round(last.t * 1e9)]
        for module, pair in [(0, 0), (2, 7), (4, 15)]:
            rows = seen[(seen["module"] == module) & (seen["pair"] == pair)]
            p = last.pairs[module * 16 + pair]
            assert p["samples"] == len(rows)
            assert p["code"] == rows["code_count"][-1]
            assert p["sampled_v"] == rows["sampled_V"][-1]
