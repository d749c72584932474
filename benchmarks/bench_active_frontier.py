"""Speed of the optimal active full car, printed as figures (not a test: machines here are noisy,
so compare the figures within one run, with the load average printed beside them).

    .venv/bin/python benchmarks/bench_active_frontier.py

Targets (issue 21): one optimal controller under 100 ms, a 20-point full-car frontier under 2 s,
so the page can draw the frontiers as the road settings change (a frontier already computed
for the same design, road and weights comes from the cache at once).
"""

from __future__ import annotations

import os
import sys
import time
import timeit
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the checkout, installed or not

import vehicle_model as vm
from vehicle_model.active_frontier import _cached_frontier


def best_ms(statement, number: int, repeat: int = 5) -> float:
    """Best of `repeat` repeats of `number` calls, per call, in ms."""
    return min(timeit.repeat(statement, number=number, repeat=repeat)) / number * 1e3


def load_average() -> str:
    one, five, fifteen = os.getloadavg()
    return f"load average {one:.2f}, {five:.2f}, {fifteen:.2f} (1, 5, 15 min) on {os.cpu_count()} cores"


def main() -> None:
    car = vm.presets["sedan"]
    vehicle, suspension = car.vehicle, car.suspension
    road = vm.Road.iso8608("C", speed=25.0)
    print(load_average())
    print("one optimal controller (Riccati equation, gains, metrics on the ISO road):")
    for label, preview in (("no preview", None), ("wheelbase preview", 0.0), ("2 m look-ahead", 2.0)):
        ms = best_ms(lambda preview=preview: vm.optimal_active(vehicle, suspension, road, preview_distance=preview), 5)
        print(f"  {label:18s} {ms:7.1f} ms")
    print("20-point frontier, comfort against road holding (cold: the cache cleared before each run):")
    for label, preview in (("no preview", None), ("wheelbase preview", 0.0), ("2 m look-ahead", 2.0)):

        def cold(preview=preview) -> None:
            _cached_frontier.cache_clear()
            vm.active_frontier(vehicle, suspension, road, preview_distance=preview)

        print(f"  {label:18s} {best_ms(cold, 1, 3) / 1e3:7.2f} s")
    vm.active_frontier(vehicle, suspension, road)
    start = time.perf_counter()
    vm.active_frontier(vehicle, suspension, road)
    print(f"  the same frontier asked again (from the cache): {(time.perf_counter() - start) * 1e3:.3f} ms")
    bump = vm.CosineBump(height=0.05, length=2.0)
    print("a drive over a 5 cm, 2 m bump, 3 s at 1 kHz (optimal_active_drive):")
    for label, preview in (("no preview", None), ("wheelbase preview", 0.0), ("2 m look-ahead", 2.0)):
        controller = vm.optimal_active(vehicle, suspension, road, preview_distance=preview)
        ms = best_ms(lambda controller=controller: vm.optimal_active_drive(controller, bump, duration_s=3.0), 2, 3)
        print(f"  {label:18s} {ms:7.1f} ms")
    print(load_average())


if __name__ == "__main__":
    main()
