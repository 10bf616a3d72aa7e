"""Long calls release the GIL: another Python thread runs while a run advances, and a
second call into the same Simulation meanwhile is refused (RuntimeError), not raced."""

import threading
import time

import skinsim


def test_advance_releases_the_gil_and_refuses_a_second_caller(rectangle):
    sim = skinsim.Simulation(rectangle, set={"sim.max_time": 20}, traces=False)
    sim.advance_to(0.001)  # compiled and started: what follows is the run itself
    done = threading.Event()
    worker = threading.Thread(target=lambda: (sim.advance_to(20), done.set()))
    worker.start()
    ticks = refused = 0
    while not done.is_set():
        ticks += 1
        try:
            sim.probe()
        except RuntimeError as e:
            assert "another thread" in str(e)
            refused += 1
        time.sleep(0.002)
    worker.join()
    assert ticks >= 5 and refused >= 1
    assert sim.over and sim.finish()["sim_time_s"] > 10
