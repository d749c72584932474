"""`python -m vehicle_model`: print the natural modes of the default sedan."""

import pandas as pd

import vehicle_model as vm


def main() -> None:
    car = vm.presets["sedan"]
    table = vm.modes(car.vehicle, car.suspension)
    with pd.option_context("display.float_format", "{:.3f}".format, "display.width", 120):
        print(f"{car.name}: {car.description}\n")
        print(table.summary().to_string(index=False))
    centres = vm.pitch_and_bounce_centres(car.vehicle, car.suspension)
    print(
        f"\nbounce centre {centres.bounce_centre_x:+.2f} m, pitch centre {centres.pitch_centre_x:+.2f} m "
        "(forward of the CG)"
    )


if __name__ == "__main__":
    main()
