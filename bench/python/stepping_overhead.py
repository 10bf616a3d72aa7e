"""The cost of stepping a run from Python (issue 18): one run of a scenario as one batch call
(Simulation.run()), and the same run advanced in 1 ms steps from a Python loop (and, for
scale, with a probe at every step), in CPU seconds of this process (time.process_time, so
that other work on the machine does not count), best of REPS. The traces of the stepped runs
are checked to be the batch run's. With SKINSIM_EXE set, also `skinsim run -q --no-plot` of
the same scenario (the child's CPU seconds), for scale.

    SKINSIM_EXE=build/apps/skinsim PYTHONPATH=build/python /usr/bin/python3 \
        bench/python/stepping_overhead.py scenarios/paper/rectangle.yaml [REPS]
"""

import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import skinsim


def cpu(f):
    t0 = time.process_time()
    r = f()
    return time.process_time() - t0, r


def batch(scenario, folder):
    sim = skinsim.Simulation(scenario, out=folder, force=True, plots=False)
    return sim.run()["trace_sha256"]


def stepped(scenario, folder, probe):
    sim = skinsim.Simulation(scenario, out=folder, force=True, plots=False)
    k = 0
    while not sim.over:
        k += 1
        sim.advance_to(k * 1e-3)
        if probe:
            sim.probe()
    return sim.finish()["trace_sha256"]


def cli_cpu(exe, scenario, folder):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([exe, "run", scenario, "-o", folder, "-q", "--no-plot", "--force"],
                   check=False, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)


def main():
    scenario = sys.argv[1]
    reps = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    with tempfile.TemporaryDirectory() as tmp:
        times = {"batch": [], "1 ms steps": [], "1 ms steps + probe": []}
        exe = os.environ.get("SKINSIM_EXE")
        if exe:
            times["skinsim run (CLI)"] = []
        hashes = set()
        for _ in range(reps):
            t, h = cpu(lambda: batch(scenario, tmp + "/b"))
            times["batch"].append(t)
            hashes.add(h)
            t, h = cpu(lambda: stepped(scenario, tmp + "/s", False))
            times["1 ms steps"].append(t)
            hashes.add(h)
            t, h = cpu(lambda: stepped(scenario, tmp + "/p", True))
            times["1 ms steps + probe"].append(t)
            hashes.add(h)
            if exe:
                times["skinsim run (CLI)"].append(cli_cpu(exe, scenario, tmp + "/c"))
        assert len(hashes) == 1, "a stepped run's traces differ from the batch's"
        base = min(times["batch"])
        for name, ts in times.items():
            print(f"{name:20s} best {min(ts):7.3f} s  median {statistics.median(ts):7.3f} s  "
                  f"overhead {100 * (min(ts) / base - 1):+6.1f} %")


if __name__ == "__main__":
    main()
