"""The Dask sweep's scaling (issue 22 item 5): one follow-bench task list run serially and on
LocalClusters of single-threaded workers, the per-task overhead of a cluster (trivial tasks),
its start-up, and an Amdahl-style estimate for more workers from those figures. Command line:
`python -m quadfmu.cli.scaling_dask`.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field

from quadfmu.bench.follow_bench import run_task

FORMULA = "T(P) = S + N * o + ceil(N / P) * c"


def trivial(k: int) -> int:
    """A task that returns at once: what a cluster costs per task beyond the work."""
    return k


def same_rows(a: list[dict], b: list[dict]) -> bool:
    """Equal rows, NaN equal to NaN (the metrics use NaN for "nothing to measure")."""

    def same(x, y) -> bool:
        if isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y):
            return True
        return x == y

    return len(a) == len(b) and all(
        r.keys() == s.keys() and all(same(r[k], s[k]) for k in r) for r, s in zip(a, b))


@dataclass
class ClusterRun:
    """One LocalCluster: its start-up, the sweep and the trivial tasks on it."""
    workers: int
    startup: float
    sweep: float
    trivial_tasks: int
    trivial_wall: float
    identical: bool

    @property
    def overhead(self) -> float:
        """Wall time per trivial task [s]."""
        return self.trivial_wall / self.trivial_tasks


@dataclass
class Measurement:
    tasks: int
    serial: float
    clusters: list[ClusterRun] = field(default_factory=list)
    families: list[str] = field(default_factory=list)
    seeds: int = 0
    stop: float = 0.0

    @property
    def per_task(self) -> float:
        """The mean serial cost of one task, c [s]."""
        return self.serial / self.tasks


def run_serial(tasks: list[dict]) -> tuple[list[dict], float]:
    started = time.perf_counter()
    rows = [run_task(t) for t in tasks]
    return rows, time.perf_counter() - started


def run_cluster(tasks: list[dict], workers: int, trivial_tasks: int, serial_rows: list[dict]) -> ClusterRun:
    """A fresh LocalCluster of `workers` single-threaded worker processes: the time until every
    worker has joined, the sweep (submit to the last row back, rows in task order), then
    `trivial_tasks` trivial tasks on the same (warm) cluster, the best of two batches."""
    from dask.distributed import Client, LocalCluster

    started = time.perf_counter()
    # the workers' shutdown noise (a heartbeat to a scheduler already gone) is not an error
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=logging.CRITICAL)
    client = Client(cluster)
    try:
        client.wait_for_workers(workers)
        startup = time.perf_counter() - started
        started = time.perf_counter()
        rows = client.gather(client.map(run_task, tasks, pure=False))
        sweep = time.perf_counter() - started
        batches = []
        for _ in range(2):
            started = time.perf_counter()
            client.gather(client.map(trivial, range(trivial_tasks), pure=False))
            batches.append(time.perf_counter() - started)
    finally:
        client.close()
        cluster.close()
    return ClusterRun(workers, startup, sweep, trivial_tasks, min(batches), same_rows(rows, serial_rows))


def measure(tasks: list[dict], workers: list[int], trivial_tasks: int) -> Measurement:
    rows, serial = run_serial(tasks)
    m = Measurement(len(tasks), serial)
    for w in workers:
        m.clusters.append(run_cluster(tasks, w, trivial_tasks, rows))
    return m


def estimate(n: int, p: int, startup: float, overhead: float, per_task: float) -> float:
    """FORMULA: the start-up S and the per-task overhead o paid in series (the scheduler hands
    out one task at a time; no overlap with the work assumed), the work c per task in parallel
    on P workers, whole tasks per worker."""
    return startup + n * overhead + math.ceil(n / p) * per_task


def render(m: Measurement, estimate_for: list[tuple[str, int, float]], cores: int = 64) -> str:
    """Markdown: the sweep table, the overhead table, the check of the formula against the
    measured clusters, and the estimate for `cores` workers for each (label, tasks, c)."""
    c = m.per_task
    lines = [f"# The Dask sweep's scaling (`python -m quadfmu.cli.scaling_dask`)", "",
             f"Task list: follow-bench, families {', '.join(m.families)}; seeds 1-{m.seeds}; both methods; "
             f"{m.stop:g} s each: N = {m.tasks} tasks. Serial: one after the other in this process. Each cluster: a "
             "fresh `LocalCluster` of single-threaded worker processes; the sweep is timed from the submission to "
             "the last row (start-up apart).", "",
             "| run | workers | sweep wall [s] | per task [s] | speed-up | start-up [s] | speed-up with start-up | rows as serial |",
             "|---|---|---|---|---|---|---|---|",
             f"| serial | 1 (this process) | {m.serial:.2f} | {c:.3f} | 1.00 | 0 | 1.00 | - |"]
    for r in m.clusters:
        lines.append(f"| LocalCluster | {r.workers} | {r.sweep:.2f} | {r.sweep / m.tasks:.3f} | {m.serial / r.sweep:.2f} "
                     f"| {r.startup:.2f} | {m.serial / (r.sweep + r.startup):.2f} | {'identical' if r.identical else 'DIFFERENT'} |")
    lines += ["", "Per-task overhead: the same clusters (warm) running trivial tasks (a function that returns "
              "its argument), the wall time over the count (the best of two batches):", "",
              "| workers | trivial tasks | wall [s] | overhead o per task [ms] |", "|---|---|---|---|"]
    for r in m.clusters:
        lines.append(f"| {r.workers} | {r.trivial_tasks} | {r.trivial_wall:.3f} | {r.overhead * 1e3:.2f} |")
    ref = max(m.clusters, key=lambda r: r.workers)
    s, o = ref.startup, ref.overhead
    lines += ["", f"## An estimate for {cores} cores (an estimate, not a measurement)", "",
              f"`{FORMULA}`: S the cluster start-up, o the per-task overhead (paid in series: the scheduler hands "
              "out one task at a time, no overlap with the work assumed), c the serial cost of one task, N tasks, "
              f"P workers. From the {ref.workers}-worker cluster: S = {s:.2f} s, o = {o * 1e3:.2f} ms; c = {c:.3f} s "
              f"(serial mean). The speed-up is N c / T(P); it cannot pass N c / (S + N o) however many workers.", "",
              "The formula against the measured clusters (each with its own o; S left out, as the sweep wall leaves "
              "it out):", "",
              "| workers | predicted sweep [s] | measured [s] |", "|---|---|---|"]
    for r in m.clusters:
        lines.append(f"| {r.workers} | {estimate(m.tasks, r.workers, 0.0, r.overhead, c):.2f} | {r.sweep:.2f} |")
    lines += ["", f"| task list | N | c [s] | serial N c [s] | T({cores}) [s] | speed-up on {cores} | bound N c / (S + N o) |",
              "|---|---|---|---|---|---|---|"]
    for label, n, per_task in estimate_for:
        t = estimate(n, cores, s, o, per_task)
        lines.append(f"| {label} | {n} | {per_task:.3f} | {n * per_task:.1f} | {t:.2f} | {n * per_task / t:.1f} "
                     f"| {n * per_task / (s + n * o):.1f} |")
    lines += ["", "Assumptions of the estimate: the measured c holds on each of the cluster's cores (no shared "
              "memory-bandwidth or file-system limit; the tasks of another task list cost what this subset's do "
              "on average), o and S are as on this 2-core machine (where the scheduler and the client share the "
              "cores with the workers, so o is if anything high), and the tasks divide evenly (the longest "
              "task, not the mean, bounds the tail when N / P is small)."]
    return "\n".join(lines) + "\n"
