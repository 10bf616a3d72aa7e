"""Bad input from Python: wrong types are TypeErrors; unknown keys, out-of-range values and
broken files are skinsim.InputError (a ValueError) carrying the command line's text,
key path and FILE:LINE:COL included; misuse of a run (after finish, before the first step)
is refused with a reason."""

import math

import pytest
import skinsim
from conftest import cli

BAD_SETS = [
    {"sim.max_time": -1},
    {"arm.nope": 3},
    {"world.obstacles[0].albedo": 2},
    {"sim.max_tme": 3},
    {"host.targets": 5},
    {"sim.fidelity": "spice"},
    {"hardware.adc.bits": 0},
    {"sim.max_time": float("nan")},
    {"sim.max_time": [1, 2]},
]


def cli_sets(sets):
    args = []
    for text in skinsim._args.set_list(sets):
        args += ["--set", text]
    return args


@pytest.mark.parametrize("sets", BAD_SETS, ids=lambda s: next(iter(s)))
def test_bad_set_gives_the_command_lines_message(rectangle, skinsim_exe, sets, tmp_path):
    code, _, err = cli(skinsim_exe, "run", rectangle, "-o", str(tmp_path / "o"), "-q",
                       *cli_sets(sets), check=False)
    assert code == 2
    with pytest.raises(skinsim.InputError) as e:
        skinsim.Simulation(rectangle, set=sets)
    assert str(e.value) == err.strip()
    key = next(iter(sets))
    assert key.split("[")[0] in str(e.value)
    assert isinstance(e.value, ValueError)


def test_broken_file_gives_file_line_col(tmp_path, skinsim_exe):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nsim:\n  max_tme: 3\nhost:\n  targets: 5\n")
    code, _, err = cli(skinsim_exe, "run", str(bad), "-o", str(tmp_path / "o"), check=False)
    assert code == 2
    with pytest.raises(skinsim.InputError) as e:
        skinsim.Simulation(bad)
    assert str(e.value) == err.strip()
    assert f"{bad}:3:3: error: sim.max_tme: unknown key; did you mean 'max_time'?" in str(e.value)
    with pytest.raises(skinsim.InputError, match="cannot be opened|does not exist|no such"):
        skinsim.Simulation(tmp_path / "missing.yaml")


def test_dict_scenario_is_checked_like_a_file():
    with pytest.raises(skinsim.InputError, match="sim.max_time: expected a duration"):
        skinsim.Simulation({"sim": {"max_time": -2}})
    sim = skinsim.Simulation({"name": "free", "host": {"targets": [{"theta1_deg": 20, "theta2_deg": 0}]},
                              "expect": {"leg_results": ["reached"]}, "sim": {"max_time": 0.2}},
                             traces=False)
    summary = sim.finish()
    assert summary["scenario"] == "free"
    assert summary["sim_time_s"] == pytest.approx(0.2)


@pytest.mark.parametrize(
    "call",
    [
        lambda r: skinsim.Simulation(3),
        lambda r: skinsim.Simulation(r, set="sim.max_time=3"),
        lambda r: skinsim.Simulation(r, set={3: 1}),
        lambda r: skinsim.Simulation(r, set={"sim.max_time": object()}),
        lambda r: skinsim.Simulation(r, set=["sim.max_time=1", 2]),
        lambda r: skinsim.Simulation(r, shuffle="x"),
    ],
)
def test_wrong_types_are_type_errors(rectangle, call):
    with pytest.raises(TypeError):
        call(rectangle)


def test_times_and_kinds_are_checked(rectangle):
    sim = skinsim.Simulation(rectangle, set={"sim.max_time": 0.5}, traces=False)
    for t in (math.nan, math.inf, -1.0):
        with pytest.raises(skinsim.InputError, match="advance_to"):
            sim.advance_to(t)
    with pytest.raises(TypeError):
        sim.advance_to("1 s")
    with pytest.raises(skinsim.InputError, match="did you mean 'planner.step'"):
        sim.step("planner.stpe")
    assert sim.advance_to(1e300) == pytest.approx(0.5)  # clamped to sim.max_time
    assert sim.over
    assert not sim.step("planner").found
    sim.finish()
    with pytest.raises(skinsim.InputError, match="finished"):
        sim.advance_to(0.6)
    with pytest.raises(skinsim.InputError, match="finished"):
        sim.set({"world.obstacles": []})
    with pytest.raises(skinsim.InputError, match="no traces"):
        sim.signals()


def test_changes_between_steps_are_checked(rectangle, tmp_path):
    sim = skinsim.Simulation(rectangle, set={"sim.max_time": 1}, traces=False)
    sim.advance_to(0.2)
    with pytest.raises(skinsim.InputError) as e:
        sim.set({"sim.seed": 4})
    assert str(e.value) == ("--set sim.seed=4: error: sim.seed: cannot change during a run "
                            "(world, host.targets, faults and expect can)")
    with pytest.raises(skinsim.InputError, match=r"albedo: expected a number in \[0, 1\], got 2"):
        sim.set({"world.obstacles[0].albedo": 2})
    with pytest.raises(skinsim.InputError, match="opens at or after now"):
        sim.set({"faults": [{"kind": "dead_led", "module": 0, "pair": 1, "from": "0.1 s"}]})
    with pytest.raises(skinsim.InputError, match="before the run's first step"):
        sim.run(out=tmp_path / "late")
    assert sim.edits() == []
    sim.set({"world.obstacles[0].x_m": 0.55})
    assert [s for _, s in sim.edits()] == [["world.obstacles[0].x_m=0.55"]]
    assert sim.finish()["edits"][0]["set"] == ["world.obstacles[0].x_m=0.55"]


def test_output_folder_rule_is_the_command_lines(tmp_path, rectangle):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "thesis.tex").write_text("keep")
    with pytest.raises(skinsim.InputError, match="not made by skinsim|not empty"):
        skinsim.Simulation(rectangle, out=mine)
    assert (mine / "thesis.tex").read_text() == "keep"
