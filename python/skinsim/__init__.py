"""skinsim from Python: the co-simulation of the Cheung & Lumelsky (1989) sensor-skin arm.

    import skinsim
    sim = skinsim.Simulation("scenarios/paper/rectangle.yaml", set={"sim.max_time": 5})
    summary = sim.run(out="/tmp/rectangle")   # the folder `skinsim run` writes
    signals = sim.signals()                   # numpy structured array (DataFrame with pandas)

or step by step: ``sim.advance_to(t)``, ``sim.step("planner.step")``, ``sim.probe()``,
``sim.set({...})`` between steps, then ``sim.finish()``. Also ``skinsim.cspace``,
``skinsim.receiver``, ``skinsim.study``. Bad input raises ``skinsim.InputError`` (a
ValueError) with the command line's text (``FILE:LINE:COL: error: ...``). See docs/python.md.
"""

from ._skinsim import InputError, InternalError, NumericalError, __version__
from .simulation import Probe, Simulation, StepResult
from .tools import CspaceMap, cspace, event_kinds, read_trace, receiver, study, trace_hash

__all__ = [
    "CspaceMap",
    "InputError",
    "InternalError",
    "NumericalError",
    "Probe",
    "Simulation",
    "StepResult",
    "__version__",
    "cspace",
    "event_kinds",
    "read_trace",
    "receiver",
    "study",
    "trace_hash",
]
