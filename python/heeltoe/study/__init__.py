"""Parameter studies of walking scenarios on Dask.distributed (docs/python.md, "Studies").

    from heeltoe.study import Study, run_study, read_table
    study = Study("scenarios/maeba_walk_feedback.scn",
                  grid={"K": [0.02, 0.1, 0.3], "x0": [7.0, 9.0]},
                  set={"ground.region": "{x0} 0 {K} slippery"})
    run_study(study, "ice.csv")              # a LocalCluster on this machine's cores; resumes an existing ice.csv
    table = read_table("ice.csv")            # one row per run: parameters, outcome, time, distance, ...

The command: python -m heeltoe.study STUDY.toml --out results.csv [--workers N | --scheduler tcp://host:port].
"""
from .engine import dask_client, run_study  # noqa: F401
from .plot import plot_outcomes  # noqa: F401
from .runner import OUTCOME_COLUMNS, BaseScenario, run_one  # noqa: F401
from .spec import Study, StudyError, load_study  # noqa: F401
from .table import read_table  # noqa: F401
