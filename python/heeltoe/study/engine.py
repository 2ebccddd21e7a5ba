"""Running a study: on Dask.distributed (a LocalCluster on this machine's cores by default, or the cluster of a
scheduler address), or one run after another in this process. Rows are written as runs finish; runs already in
the table are not run again (resume). A run whose worker dies is run again on another worker by the scheduler (up
to distributed.scheduler.allowed-failures deaths, then its row records the error)."""
import contextlib
import logging
import os
import uuid

from .progress import Progress
from .runner import OUTCOME_COLUMNS, BaseScenario, run_one
from .table import ResultTable

# Deaths of a worker running one run before that run is given up (Dask's own default is 3).
WORKER_DEATHS = 3


def columns_of(study):
    return ["run"] + study.parameter_names() + OUTCOME_COLUMNS


@contextlib.contextmanager
def dask_client(workers=None, scheduler=None):
    """A client of the cluster at `scheduler`, or of a new LocalCluster of `workers` processes (default: one per
    core), one thread each (a run holds its core)."""
    import dask
    from distributed import Client, LocalCluster
    if scheduler:
        with Client(scheduler) as client:
            yield client
        return
    with dask.config.set({"distributed.scheduler.allowed-failures": WORKER_DEATHS}):
        cluster = LocalCluster(n_workers=workers or os.cpu_count(), threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        try:
            with Client(cluster) as client:
                yield client
        finally:
            cluster.close()


def _failed_row(run_id, parameters, error):
    """The row of a run that never returned (its workers died, or the task raised)."""
    row = {"run": run_id, **parameters}
    row.update({c: "" for c in OUTCOME_COLUMNS})
    row.update(outcome="error", error="%s: %s" % (type(error).__name__, error))
    return row


def _on_dask(client, base, pending, runner, table, bar):
    from distributed import as_completed
    # Keys unique to this call: a client may run the same study twice, and a key must never name two computations.
    call = uuid.uuid4().hex[:8]
    futures = {}
    for run_id, parameters, overrides in pending:
        key = "heeltoe-%s-%s" % (run_id, call)
        f = client.submit(runner, base, run_id, parameters, overrides, key=key, pure=False)
        futures[f] = (run_id, parameters)
    for f in as_completed(futures):
        run_id, parameters = futures[f]
        try:
            # Waits when the result was lost with its worker after finishing: the scheduler computes it again.
            row = f.result()
        except Exception as e:  # the run's workers died too often (KilledWorker), or the task raised
            row = _failed_row(run_id, parameters, e)
        table.write(row)
        bar.add(row["outcome"] in ("failed", "error"))
        f.release()


def run_study(study, out, workers=None, scheduler=None, serial=False, progress=True, runner=run_one, client=None):
    """Runs every run of `study` not yet in the table `out` (CSV); returns the number of runs made now.

    serial: one after another in this process (no Dask). client: an existing distributed.Client to use."""
    base = BaseScenario(study.scenario)
    tasks = study.tasks()
    table = ResultTable(out, columns_of(study))
    pending = [t for t in tasks if t[0] not in table.done]
    stream = None if progress else open(os.devnull, "w")
    bar = Progress(len(tasks), already=len(tasks) - len(pending), stream=stream)
    try:
        if not pending:
            pass
        elif serial:
            for run_id, parameters, overrides in pending:
                row = runner(base, run_id, parameters, overrides)
                table.write(row)
                bar.add(row["outcome"] in ("failed", "error"))
        elif client is not None:
            _on_dask(client, base, pending, runner, table, bar)
        else:
            with dask_client(workers, scheduler) as new_client:
                _on_dask(new_client, base, pending, runner, table, bar)
    finally:
        bar.finish()
        table.close()
        if stream is not None:
            stream.close()
    return len(pending)
