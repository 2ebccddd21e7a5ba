"""heeltoe: dynamics of walking robots with flat feet, from Python (docs/python.md).

    import heeltoe as ht
    model = ht.load_urdf("models/maeba_biped/maeba_biped.urdf", ht.Base.Planar)
    data = ht.Data(model)
    q = model.neutral_configuration()
    tau = ht.rnea(model, data, q, v, a)      # a new array; data.tau is the same numbers, a view without copy

The C++ API (include/heeltoe/) under the same names, NumPy arrays in and out, heeltoe's errors as exceptions with
the C++ messages; walking runs as NumPy arrays or pandas DataFrames (heeltoe.tables); parameter studies on Dask
(heeltoe.study).
"""
from ._heeltoe import *  # noqa: F401,F403
from ._heeltoe import ArgumentError, Error, ModelError, ScenarioError, SolverError  # noqa: F401
from .scenario import load_scenario, scenario_from_dict, scenario_text  # noqa: F401
from .tables import event_frame, event_table, state_frame  # noqa: F401

__version__ = "0.1.0"
