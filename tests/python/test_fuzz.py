"""A few hundred seeded random calls of the Python API, good and bad arguments mixed, never
crash the interpreter: every call returns or raises a Python exception of the API's
(skinsim.InputError, TypeError, ValueError, RuntimeError)."""

import faulthandler
import math
import random

import skinsim

faulthandler.enable()

ALLOWED = (skinsim.InputError, skinsim.NumericalError, TypeError, ValueError, RuntimeError)

KEYS = ["world.obstacles[0].x_m", "world.obstacles[0].y_m", "world.obstacles[0].albedo",
        "world.obstacles[0].size_x_m", "world.obstacles", "world.arm_albedo",
        "host.targets[0].theta1_deg", "host.targets[1].theta2_deg", "host.targets",
        "faults", "expect.min_clearance_m", "expect.leg_results", "sim.seed", "arm.nope",
        "world.obstacles[5].x_m", "world", "host.allow_target_in_obstacle", ""]
KINDS = skinsim.event_kinds() + ["", "planner.", "nope", "host.watchdog ", "PLANNER"]


def value(rng):
    return rng.choice([
        rng.uniform(-2, 2), rng.randint(-5, 300), math.nan, math.inf, -math.inf, 1e308,
        "0.3", "x", "", None, True, [], [1, 2], {"a": 1}, object(), b"bytes",
        [{"kind": "dead_led", "module": rng.randint(-1, 5), "pair": rng.randint(-1, 17),
          "from": f"{rng.uniform(0, 2):.3f} s"}],
        [{"kind": rng.choice(["planner_step_skipped", "adc_bit_flip", "nope"]), "bit": 3,
          "from": f"{rng.uniform(0, 2):.3f} s", "until": f"{rng.uniform(0, 3):.3f} s"}],
        [{"theta1_deg": rng.uniform(-200, 200), "theta2_deg": rng.uniform(-200, 200)}],
        [{"name": "b", "shape": rng.choice(["box", "cylinder", "blob"]),
          "x_m": rng.uniform(-1, 1), "y_m": rng.uniform(-1, 1)}],
    ])


def time_arg(rng, now):
    return rng.choice([now + rng.uniform(0, 0.05), now + rng.uniform(0, 0.5), rng.uniform(-1, 3),
                       math.nan, math.inf, 1e300, -0.0, "1", None, [], now])


def random_call(rng, sim, tmp):
    op = rng.randrange(9)
    if op == 0:
        return sim.advance_to(time_arg(rng, sim.now))
    if op == 1:
        return sim.step(rng.choice(KINDS + [None, 3]), rng.choice([None, sim.now + 0.01, -1, "x"]))
    if op == 2:
        return sim.probe()
    if op == 3:
        k = rng.choice(KEYS)
        return sim.set({k: value(rng)} if rng.random() < 0.8 else rng.choice([k, [k], 5, None]))
    if op == 4:
        return sim.now, sim.over, sim.finished, sim.scenario(), sim.edits()
    if op == 5 and rng.random() < 0.2:
        return sim.finish(rng.random() < 0.5)
    if op == 6:
        return sim.signals() if rng.random() < 0.5 else sim.timing_monitors()
    if op == 7 and rng.random() < 0.1:
        return sim.run(out=rng.choice([None, tmp / "o", "", "/"]))
    return repr(sim)


def test_random_calls_never_crash(rectangle, tmp_path):
    rng = random.Random(18)
    calls = errors = 0
    sims = 0
    while calls < 400:
        sims += 1
        sets = {"sim.max_time": rng.choice([0.5, 1.5, 3]),
                "host.allow_target_in_obstacle": rng.random() < 0.5}
        if rng.random() < 0.2:
            sets[rng.choice(KEYS) or "sim.seed"] = value(rng)
        try:
            sim = skinsim.Simulation(rectangle, set=sets, traces=rng.random() < 0.7)
        except ALLOWED:
            errors += 1
            continue
        for _ in range(rng.randint(5, 40)):
            calls += 1
            try:
                random_call(rng, sim, tmp_path)
            except ALLOWED:
                errors += 1
        sim.close()
    assert sims > 5
    assert 0 < errors < calls  # both kinds of outcome were exercised
