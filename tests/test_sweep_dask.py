"""The Dask path of `design_sweep`: on a small local cluster it gives the local numbers."""

from __future__ import annotations

import subprocess
import sys

import dask.dataframe as dd
import pandas as pd
import pytest
from distributed import Client, LocalCluster

import vehicle_model as vm

SKYHOOK = vm.presets["sedan_skyhook"]
ROAD = vm.Road.iso8608("C", 22.0)
RATES = SKYHOOK.suspension.to_modal_rates()


@pytest.fixture(scope="module")
def designs() -> pd.DataFrame:
    return vm.latin_hypercube_designs(
        {"heave_stiffness": (40e3, 120e3), "heave_damping": (1e3, 9e3), "pitch_absolute_damping": (0.0, 20e3)},
        30,
        seed=7,
    )


@pytest.fixture(scope="module")
def client():
    with (
        LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster,
        Client(cluster) as client,
    ):
        yield client


def test_client_sweep_equals_the_local_sweep(designs, client):
    local = vm.design_sweep(SKYHOOK.vehicle, designs, ROAD, base=RATES)
    remote = vm.design_sweep(SKYHOOK.vehicle, designs, ROAD, base=RATES, client=client, partition_designs=7)
    assert len(client.scheduler_info()["workers"]) == 2
    pd.testing.assert_frame_equal(remote.frame, local.frame, rtol=1e-12)
    assert remote.frame.attrs["units"] == local.frame.attrs["units"]


def test_the_default_partition_gives_every_worker_thread_tasks(designs, client, monkeypatch):
    """2000 designs went to one task by default, so one of two workers idled; now two tasks per
    thread, each at least MIN_PARTITION_DESIGNS designs."""
    assert vm.sweep.worker_threads(client) == 2
    assert vm.sweep.partition_size(2000, 2) == 500
    assert vm.sweep.partition_size(30, 2) == vm.sweep.MIN_PARTITION_DESIGNS  # tiny sweeps: one task
    assert vm.sweep.partition_size(10**6, 2) == vm.sweep.PARTITION_DESIGNS
    many = vm.latin_hypercube_designs({"heave_stiffness": (40e3, 120e3)}, 400, seed=1)
    mapped = []
    real_map = client.map

    def recording_map(function, parts, **kwargs):
        mapped.append([len(part) for part in parts])
        return real_map(function, parts, **kwargs)

    monkeypatch.setattr(client, "map", recording_map)
    sweep = vm.design_sweep(SKYHOOK.vehicle, many, ROAD, base=RATES, client=client)
    assert mapped == [[100, 100, 100, 100]] and len(sweep.frame) == 400


def test_dask_dataframe_sweep_is_lazy_and_equals_the_local_sweep(designs, client):
    local = vm.design_sweep(SKYHOOK.vehicle, designs, ROAD, base=RATES)
    lazy = vm.design_sweep(SKYHOOK.vehicle, dd.from_pandas(designs, npartitions=3), ROAD, base=RATES)
    assert isinstance(lazy, dd.DataFrame) and lazy.npartitions == 3
    result = client.compute(lazy).result()
    pd.testing.assert_frame_equal(result, local.frame, rtol=1e-12, check_freq=False)


def test_the_bound_is_the_cluster_bound_with_a_client(designs, client):
    with pytest.raises(ValueError, match=r"at most 10 designs per request \(the bound here is 10000000\)"):
        vm.design_sweep(SKYHOOK.vehicle, designs, ROAD, base=RATES, client=client, max_designs=10)


def test_the_library_and_its_sweeps_do_not_import_dask():
    code = (
        "import sys, vehicle_model as vm; import pandas as pd;"
        "car = vm.presets['sedan']; road = vm.Road.iso8608('C', 20.0);"
        "vm.design_sweep(car.vehicle, pd.DataFrame({'heave_damping': [2e3]}), road, base=car.suspension);"
        "print(any(m == 'dask' or m.startswith(('dask.', 'distributed')) for m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
