"""Designs per second of `design_sweep`: batched against a loop over `ride_metrics` on one
process, and on a local Dask cluster of two single-threaded workers (needs the `sweep` extra).
Figures, not a test: the load average is printed beside them, since machines here are shared.

Where a cluster's time goes is printed too: the workers' CPU time per design (against the one
process's) and the share of a core each worker got. On Linux with autogroup scheduling
(/proc/sys/kernel/sched_autogroup_enabled = 1) the CPU is shared between sessions first and
between the processes of a session after: a LocalCluster's workers are started in the session
of the process that starts them, so while other sessions keep the cores busy, the two workers
and the client share one session's share, no more CPU than one process gets. Workers started on
their own (`dask worker`, a job scheduler, a container) each have their own session; the
benchmark runs the cluster both ways (`os.setsid` in each worker for the second).

A worker also spends more CPU per design than the one process: Dask starts its workers with
MALLOC_TRIM_THRESHOLD_=65536, which has glibc give freed memory back at once and map every array
of 128 kB or more afresh, so a chunk's temporaries page-fault on each use (the page faults per
design are printed). The last setup raises both thresholds for the workers (`KEPT_HEAP`).

    python3 benchmarks/bench_sweep.py [n_designs]
"""

from __future__ import annotations

import os
import resource
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the checkout, installed or not

import vehicle_model as vm

REPEAT = 3

KEPT_HEAP = {f"distributed.nanny.pre-spawn-environ.MALLOC_{name}_THRESHOLD_": 2**30 for name in ("TRIM", "MMAP")}
"""Dask's setting for its workers' glibc heap, raised: by default it trims the heap at every free
(MALLOC_TRIM_THRESHOLD_=65536, which also freezes the mmap threshold at 128 kB)."""

SETUPS = (
    ("workers in this session", False, {}),
    ("each worker in its own session", True, {}),
    ("own sessions, heap kept", True, KEPT_HEAP),
)


def load() -> str:
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


def autogroup() -> str:
    try:
        return Path("/proc/sys/kernel/sched_autogroup_enabled").read_text().strip()
    except OSError:
        return "unknown"


def designs(n: int):
    return vm.latin_hypercube_designs(
        {
            "heave_stiffness": (40e3, 120e3),
            "pitch_damping": (4e3, 15e3),
            "heave_absolute_damping": (0.0, 20e3),
            "roll_stiffness": (40e3, 150e3),
        },
        n,
        seed=0,
    )


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 4000
    car = vm.presets["sedan_skyhook"]
    road = vm.Road.iso8608("C", 22.0)
    frame = designs(n)
    base = car.suspension.to_modal_rates()
    vm.design_sweep(car.vehicle, frame.iloc[:4], road, base=base)  # warm the per-vehicle caches

    n_loop = min(n, 200)
    loop_rows = [
        vm.ModalRates(**{**vars(base), **row}).to_suspension() for row in frame.iloc[:n_loop].to_dict("records")
    ]
    print(f"design_sweep of the sedan on a class C road at 79 km/h, {os.cpu_count()} cores ({load()}):")
    loop, one_wall, (one_cpu, _) = interleaved(
        lambda: [vm.ride_metrics(car.vehicle, s, road) for s in loop_rows],
        lambda: vm.design_sweep(car.vehicle, frame, road, base=base),
        usage,
    )
    looped, batched = loop / n_loop, one_wall / n
    print(f"  loop over ride_metrics ({n_loop} designs): {looped * 1e3:6.3f} ms/design, {1 / looped:7.0f} designs/s")
    print(f"  batched, one process ({n} designs):   {batched * 1e3:6.3f} ms/design, {1 / batched:7.0f} designs/s, "
          f"CPU {one_cpu / n * 1e3:.3f} ms/design")  # fmt: skip
    print(f"  batched / loop: {looped / batched:.1f}x faster per design  ({load()})")

    try:
        import dask
        from distributed import Client, LocalCluster
    except ImportError:
        print("  (no Dask: install the sweep extra for the cluster figures)")
        return
    faults = usage()[1]
    vm.design_sweep(car.vehicle, frame, road, base=base)
    print(f"  one process: {(usage()[1] - faults) / n:.1f} page faults per design")
    print(f"  local cluster, 2 worker processes of 1 thread (autogroup scheduling: {autogroup()}):")
    for where, own_sessions, settings in SETUPS:
        with (
            dask.config.set(settings),
            LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster,
            Client(cluster) as client,
        ):
            if own_sessions:
                client.run(os.setsid)  # each worker its own session, as workers started on their own are

            def workers_usage(client=client) -> np.ndarray:
                return sum(client.run(usage).values())

            cases = [("default partition", None)] + [("all in one task (the old default)", n)] * (not settings)
            for label, partition in cases[: 2 if own_sessions else 1]:
                run = lambda p=partition, c=client: vm.design_sweep(car.vehicle, frame, road, base=base,  # noqa: E731
                                                                    client=c, partition_designs=p)  # fmt: skip
                run()  # ship the code and warm the workers' caches
                alone, wall, (cpu, faults) = interleaved(
                    lambda: vm.design_sweep(car.vehicle, frame, road, base=base), run, workers_usage
                )
                print(
                    f"    {where}, {label}: {wall / n * 1e3:6.3f} ms/design, {n / wall:7.0f} designs/s, "
                    f"{alone / wall:.2f}x one process (run in turn with it: {alone / n * 1e3:.3f} ms/design); "
                    f"workers' CPU {cpu / n * 1e3:.3f} ms/design, {cpu / wall / 2:.0%} of a core each, "
                    f"{faults / n:.1f} page faults per design ({load()})"
                )


def usage() -> np.ndarray:
    """This process's CPU time [s] and minor page faults (memory the kernel maps at first touch)."""
    counts = resource.getrusage(resource.RUSAGE_SELF)
    return np.array([counts.ru_utime + counts.ru_stime, counts.ru_minflt])


def interleaved(first, second, second_usage) -> tuple[float, float, np.ndarray]:
    """The best wall times [s] of `REPEAT` runs of `first` and of `second`, one of each in turn (so
    both see the same load), and what `second_usage` counts in the best run of `second`."""
    firsts, seconds = [], []
    for _ in range(REPEAT):
        start = time.perf_counter()
        first()
        firsts.append(time.perf_counter() - start)
        start, before = time.perf_counter(), second_usage()
        second()
        seconds.append((time.perf_counter() - start, second_usage() - before))
    wall, counts = min(seconds, key=lambda run: run[0])
    return min(firsts), wall, counts


if __name__ == "__main__":
    main()
