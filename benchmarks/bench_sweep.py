"""Designs per second of `design_sweep`: batched against a loop over `ride_metrics` on one
process, and on a local Dask cluster of two workers (needs the `sweep` extra), with the default
partition (two tasks per worker thread) and with every design in one task (the old default). Figures, not a
test: the load average is printed beside them, since machines here are shared.

    python3 benchmarks/bench_sweep.py [n_designs]
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the checkout, installed or not

import vehicle_model as vm


def load() -> str:
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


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


def best_seconds(run, repeat: int = 3) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 2000
    car = vm.presets["sedan_skyhook"]
    road = vm.Road.iso8608("C", 22.0)
    frame = designs(n)
    base = car.suspension.to_modal_rates()
    vm.design_sweep(car.vehicle, frame.iloc[:4], road, base=base)  # warm the per-vehicle cache

    n_loop = min(n, 200)
    loop_rows = [
        vm.ModalRates(**{**vars(base), **row}).to_suspension() for row in frame.iloc[:n_loop].to_dict("records")
    ]
    print(f"design_sweep of the sedan on a class C road at 79 km/h ({load()}):")
    looped = best_seconds(lambda: [vm.ride_metrics(car.vehicle, s, road) for s in loop_rows]) / n_loop
    batched = best_seconds(lambda: vm.design_sweep(car.vehicle, frame, road, base=base)) / n
    print(f"  loop over ride_metrics ({n_loop} designs): {looped * 1e3:6.2f} ms/design, {1 / looped:7.0f} designs/s")
    print(f"  batched, one process ({n} designs):   {batched * 1e3:6.2f} ms/design, {1 / batched:7.0f} designs/s")
    print(f"  batched / loop: {looped / batched:.1f}x faster per design  ({load()})")

    try:
        from distributed import Client, LocalCluster
    except ImportError:
        print("  (no Dask: install the sweep extra for the cluster figures)")
        return
    with (
        LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster,
        Client(cluster) as client,
    ):
        client.run(lambda: None)  # workers up before the clock starts
        for label, partition in (("default partition", None), ("all in one task (the old default)", n)):
            run = lambda p=partition: vm.design_sweep(car.vehicle, frame, road, base=base, client=client,  # noqa: E731
                                                      partition_designs=p)  # fmt: skip
            run()  # ship the code and warm the workers' caches
            clustered = best_seconds(run, repeat=2) / n
            print(
                f"  local cluster, 2 worker processes, {label}: {clustered * 1e3:6.2f} ms/design, "
                f"{1 / clustered:7.0f} designs/s, {batched / clustered:.2f}x one process ({load()})"
            )


if __name__ == "__main__":
    main()
