"""Speed of the library's hot paths, printed as figures (not a test: machines here are noisy,
so compare the ratios within one run).

    .venv/bin/python benchmarks/bench_library.py
"""

from __future__ import annotations

import sys
import timeit
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the checkout, installed or not

import vehicle_model as vm


def best_ms(statement, number: int) -> float:
    """Best of five repeats of `number` calls, per call, in ms."""
    return min(timeit.repeat(statement, number=number, repeat=5)) / number * 1e3


def main() -> None:
    car = vm.presets["sedan"]
    vehicle, suspension = car.vehicle, car.suspension
    print("frequency_response, all 25 outputs x 4 inputs (one batched solve):")
    for n_freq in (100, 400, 1600):
        freq = np.geomspace(0.1, 100, n_freq)
        batched = best_ms(lambda freq=freq: vm.frequency_response(vehicle, suspension, freq), 20)
        looped = best_ms(lambda freq=freq: [vm.frequency_response(vehicle, suspension, [f]) for f in freq], 1)
        print(
            f"  {n_freq:5d} frequencies: {batched:7.2f} ms batched, {looped:8.1f} ms one call per frequency "
            f"({looped / batched:5.0f}x)"
        )
    print(f"modes (14-state eigenproblem, named): {best_ms(lambda: vm.modes(vehicle, suspension), 50):.2f} ms")
    print(f"state_space: {best_ms(lambda: vm.state_space(vehicle, suspension), 200):.3f} ms")
    quarter = vm.presets["quarter_car_25"].quarter_car
    freq = np.geomspace(0.1, 100, 400)
    print(
        f"quarter_car_response, 400 frequencies: {best_ms(lambda: vm.quarter_car_response(quarter, freq), 100):.3f} ms"
    )


if __name__ == "__main__":
    main()
