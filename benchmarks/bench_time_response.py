"""Speed of `simulate` and how much of the skyhook design's comfort gain a semi-active damper
keeps, printed as figures (not a test: machines here are noisy; the load average is printed).

    python3 benchmarks/bench_time_response.py            # timings
    python3 benchmarks/bench_time_response.py --share    # timings, then the semi-active share
"""

from __future__ import annotations

import argparse
import os
import sys
import timeit
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the checkout, installed or not

import vehicle_model as vm

SKYHOOK = vm.presets["sedan_skyhook"]
PASSIVE = vm.presets["sedan"]
BUMP = vm.CosineBump(height=0.05, length=0.5)
SEMI_ACTIVE = vm.SemiActive(min_damping_front=0.0, max_damping_front=5000.0,
                            min_damping_rear=0.0, max_damping_rear=5000.0)  # fmt: skip
"""Clipped skyhook beside the design's relative dampers, from 0 to 5 kN s/m per corner."""


def best_ms(statement, number: int, repeat: int = 5) -> float:
    """Best of `repeat` repeats of `number` calls, per call, in ms."""
    return min(timeit.repeat(statement, number=number, repeat=repeat)) / number * 1e3


def timings() -> None:
    vehicle, suspension = SKYHOOK.vehicle, SKYHOOK.suspension
    print(f"load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f} {os.getloadavg()[2]:.2f}")
    print("simulate, 3 s over a 50 mm x 0.5 m bump at 30 km/h, 500 Hz (1501 samples, every channel):")
    linear = best_ms(lambda: vm.simulate(vehicle, suspension, BUMP, 30 / 3.6), 10)
    print(f"  linear skyhook design (exact first-order hold): {linear:7.1f} ms")
    semi = best_ms(lambda: vm.simulate(vehicle, suspension, BUMP, 30 / 3.6, control=SEMI_ACTIVE), 1, 3)
    substeps = vm.simulate(vehicle, suspension, BUMP, 30 / 3.6, control=SEMI_ACTIVE).substeps
    print(f"  clipped skyhook semi-active (RK4, {substeps} substeps/sample): {semi:7.1f} ms")
    on_off = vm.SemiActive(law="on_off_skyhook")
    semi = best_ms(lambda: vm.simulate(vehicle, suspension, BUMP, 30 / 3.6, control=on_off), 1, 3)
    print(f"  on/off skyhook semi-active: {semi:7.1f} ms")
    response = vm.simulate(vehicle, suspension, BUMP, 30 / 3.6)
    print(f"  event_metrics of it: {best_ms(lambda: vm.event_metrics(response), 20):.2f} ms")
    road = vm.Road.iso8608("C", 25.0)
    ride = best_ms(lambda: vm.simulated_ride_metrics(vehicle, suspension, road, control=SEMI_ACTIVE), 1, 1)
    print(f"  simulated_ride_metrics, semi-active, class C at 90 km/h, 5 s + 30 s: {ride:7.0f} ms")


def _gain_kept(passive: float, active: float, semi: float) -> str:
    if active >= passive:
        return "the active design gains nothing here over passive, so there is no share to keep"
    return f"{(passive - semi) / (passive - active) * 100:5.1f} % of the gain kept"


def share(suspension: vm.Suspension, title: str) -> None:
    vehicle = SKYHOOK.vehicle
    print(title)
    road = vm.Road.iso8608("C", 25.0)
    frequency = {
        "passive": vm.ride_metrics(vehicle, PASSIVE.suspension, road).weighted_accel_rms,
        "active": vm.ride_metrics(vehicle, suspension, road).weighted_accel_rms,
    }
    timed = {
        name: vm.simulated_ride_metrics(vehicle, susp, road, control=control, record_s=100.0, seed=1)
        for name, susp, control in (
            ("passive", PASSIVE.suspension, None),
            ("active", suspension, None),
            ("semi-active", suspension, SEMI_ACTIVE),
        )
    }
    aw = {name: m.weighted_accel_rms for name, m in timed.items()}
    print(
        f"  class C at 90 km/h, a_w [m/s^2]: passive {aw['passive']:.3f} (frequency domain "
        f"{frequency['passive']:.3f}), active {aw['active']:.3f} ({frequency['active']:.3f}), "
        f"semi-active {aw['semi-active']:.3f}: {_gain_kept(aw['passive'], aw['active'], aw['semi-active'])}"
    )
    print(
        f"    worst DLC: passive {max(timed['passive'].dynamic_load_coefficient):.3f}, active "
        f"{max(timed['active'].dynamic_load_coefficient):.3f}, semi-active "
        f"{max(timed['semi-active'].dynamic_load_coefficient):.3f}; actuator mean power, all four: active "
        f"{timed['active'].actuator_power_total_mean:.1f} W, semi-active "
        f"{timed['semi-active'].actuator_power_total_mean:.1f} W"
    )
    bump = {
        name: vm.event_metrics(vm.simulate(vehicle, susp, BUMP, 30 / 3.6, control=control))
        for name, susp, control in (
            ("passive", PASSIVE.suspension, None),
            ("active", suspension, None),
            ("semi-active", suspension, SEMI_ACTIVE),
        )
    }
    aw = {name: m.weighted_accel_rms for name, m in bump.items()}
    vdv = {name: m.vdv for name, m in bump.items()}
    print(
        f"  50 mm x 0.5 m bump at 30 km/h, 3 s: a_w passive {aw['passive']:.3f}, active {aw['active']:.3f}, "
        f"semi-active {aw['semi-active']:.3f} m/s^2: {_gain_kept(aw['passive'], aw['active'], aw['semi-active'])}"
    )
    print(
        f"    VDV passive {vdv['passive']:.3f}, active {vdv['active']:.3f}, semi-active {vdv['semi-active']:.3f} "
        f"m/s^1.75: {_gain_kept(vdv['passive'], vdv['active'], vdv['semi-active'])}; a tire lifts off at (s): "
        + ", ".join(f"{n} {m.physical_until_s}" for n, m in bump.items())
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--share", action="store_true", help="also compute the semi-active share of the gain")
    args = parser.parse_args()
    timings()
    if args.share:
        share(SKYHOOK.suspension, f"sedan_skyhook (relative damping halved, skyhook) against sedan; {SEMI_ACTIVE}:")


if __name__ == "__main__":
    main()
