"""skinsim.cspace, skinsim.receiver and skinsim.study against the command line's outputs
for the same input (cspace.csv, the receiver's CSV, results.csv and its hash); read_trace
and trace_hash of a run folder."""

import csv
import os

import numpy as np
import pytest
import skinsim
from conftest import cli, cli_trace_hash


def test_cspace_is_the_command_lines_map(tmp_path, rectangle, skinsim_exe):
    cli(skinsim_exe, "cspace", rectangle, "-o", str(tmp_path / "c"), "--step-deg", "10",
        "--no-plot")
    m = skinsim.cspace(rectangle, step_deg=10)
    assert m.clearance_m.shape == (len(m.theta2_deg), len(m.theta1_deg)) == (37, 37)
    with open(tmp_path / "c" / "cspace.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == m.clearance_m.size
    for k, row in enumerate(rows):
        i2, i1 = divmod(k, len(m.theta1_deg))
        assert float(row["theta1_deg"]) == pytest.approx(m.theta1_deg[i1])
        assert float(row["theta2_deg"]) == pytest.approx(m.theta2_deg[i2])
        assert float(row["clearance_m"]) == m.clearance_m[i2, i1]
        assert (row["in_limits"] == "1") == m.in_limits[i2, i1]
    assert m.collides.any() and not m.collides.all()
    with pytest.raises(skinsim.InputError, match=r"step_deg must be in \[0.1, 90\]"):
        skinsim.cspace(rectangle, step_deg=0)


def test_receiver_is_the_command_lines_bench(tmp_path, skinsim_exe):
    args = dict(pulse_photocurrent_a=1e-6, ambient_a=2e-7, duration_s=2e-3,
                sample_period_s=1e-5)
    cli(skinsim_exe, "receiver", "--module", "1", "--pulse-photocurrent-a", "1e-6",
        "--ambient-a", "2e-7", "--duration-s", "2e-3", "--sample-period-s", "1e-5",
        "--fidelity", "envelope", "-o", str(tmp_path / "rx"))
    table, info = skinsim.receiver(**args, module=1, fidelity="envelope", as_frame=False)
    with open(tmp_path / "rx" / "receiver.csv") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    assert len(rows) == len(table) == 201
    for row, mine in zip(rows, table):
        for col in ("time_s", "vout_V", "v1_V", "v2_V", "vco_Hz"):
            assert float(row[col]) == pytest.approx(mine[col], rel=1e-9, abs=1e-15), col
        assert int(row["digital"]) == mine["digital"]
    assert info["derived"]["settled_analog_out_v"] > 0
    with pytest.raises(skinsim.InputError, match=r"--module must be in \[0, 5\)"):
        skinsim.receiver(**args, module=7)
    with pytest.raises(skinsim.InputError, match="photocurrents must be >= 0"):
        skinsim.receiver(1e-6, -1.0, 1e-3, 1e-5)


def test_study_is_the_command_lines(tmp_path, root, skinsim_exe):
    study = tmp_path / "tiny.yaml"
    study.write_text(
        "study:\n  name: tiny\n  kind: run\n"
        f"  base_scenario: {os.path.join(root, 'scenarios/paper/rectangle.yaml')}\n"
        "parameters:\n  - key: sim.max_time\n    values: [0.1 s]\n"
        "  - key: computers.planner.phase\n    values: [0 s, 0.8 ms]\n")
    cli(skinsim_exe, "study", str(study), "-o", str(tmp_path / "cli"), "-q", "--no-plot", "-j", "1")
    results, info = skinsim.study(study, tmp_path / "py", jobs=2, plots=False, as_frame=False)
    assert info["cases"] == 2 and info["computed"] == 2
    with open(tmp_path / "cli" / "results.csv", "rb") as a, open(tmp_path / "py" / "results.csv", "rb") as b:
        assert a.read() == b.read()
    assert len(results) == 2
    assert "planner_overruns" in results.dtype.names


def test_read_trace_and_hash(tmp_path, rectangle, skinsim_exe):
    sim = skinsim.Simulation(rectangle, set={"sim.max_time": 0.5}, out=tmp_path / "r", plots=False)
    summary = sim.run()
    cli_hash = cli_trace_hash(skinsim_exe, tmp_path / "r")
    assert skinsim.trace_hash(tmp_path / "r") == cli_hash == summary["trace_sha256"]
    planner = skinsim.read_trace(tmp_path / "r" / "planner.csv", as_frame=False)
    assert planner.dtype["mode"].kind == "U"
    assert np.all(np.diff(planner["time_ns"]) > 0)
