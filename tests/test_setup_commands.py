"""The README's two commands set up on a machine whose `python3` is the OS's own, externally
managed interpreter (PEP 668: it refuses pip installs), as Debian 12+ and Ubuntu 23.04+ have:
they install into the checkout's virtual environment (`scripts/venv.sh`), never into python3.
CI proves the test command so (`.ci/run` runs it with the OS's python3 first on the PATH);
here the app command starts the app with that PATH, reusing the venv the test command made."""

import http.client
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
from pathlib import Path

from conftest import free_port

ROOT = Path(__file__).resolve().parents[1]
OS_BIN = "/usr/bin:/bin"  # where the OS's package manager puts python3
OS_PYTHON = Path("/usr/bin/python3")
APP_COMMAND, TEST_COMMAND = "bash scripts/app.sh", "bash scripts/test.sh"
START_TIMEOUT_S = 300.0  # a few seconds with the venv made; a fresh venv downloads the dependencies


def readme_commands() -> list[str]:
    """The command lines of the README's first code block, without their comments."""
    block = re.search(r"```bash\n(.*?)```", (ROOT / "README.md").read_text(), re.DOTALL)
    assert block, "README.md must open with a bash code block of its commands"
    return [line.split("#")[0].strip() for line in block.group(1).splitlines() if line.strip()]


def test_readme_opens_with_the_two_setup_scripts():
    assert readme_commands()[:2] == [APP_COMMAND, TEST_COMMAND]


def test_ci_runs_the_readme_test_command_with_the_os_python_first():
    lines = (ROOT / ".ci" / "run").read_text().splitlines()
    assert f'PATH="{OS_BIN}:$PATH" {TEST_COMMAND}' in lines


def test_os_python_is_externally_managed():
    """PEP 668's marker, the file pip refuses to install on: EXTERNALLY-MANAGED in the interpreter's
    stdlib directory. A machine without it (a pyenv-only one) fails here rather than skipping: the
    other tests would then not prove the case the README's commands are for."""
    assert OS_PYTHON.exists(), f"no {OS_PYTHON}: this machine has no OS python3 to prove the README's commands on"
    stdlib = subprocess.run(
        [OS_PYTHON, "-c", "import sysconfig; print(sysconfig.get_path('stdlib'))"],
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    marker = Path(stdlib) / "EXTERNALLY-MANAGED"
    assert marker.is_file(), f"{OS_PYTHON} is not externally managed ({marker} missing): not the case CI must prove"


def test_app_command_starts_the_app_with_the_os_python_first():
    env = {**os.environ, "PATH": f"{OS_BIN}:{os.environ['PATH']}"}
    assert shutil.which("python3", path=env["PATH"]) == str(OS_PYTHON)
    port = free_port()
    with tempfile.TemporaryFile() as log:
        app = subprocess.Popen(
            [*APP_COMMAND.split(), "--port", str(port)],
            cwd=ROOT,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=log,
            stderr=log,
            start_new_session=True,  # its own process group, stopped as one below
        )
        try:
            deadline = time.monotonic() + START_TIMEOUT_S
            status = None
            while status != 200:
                log.seek(0)
                assert app.poll() is None, f"{APP_COMMAND} exited with {app.returncode}:\n{log.read().decode()[-3000:]}"
                assert time.monotonic() < deadline, f"{APP_COMMAND} did not answer in {START_TIMEOUT_S:.0f} s"
                time.sleep(0.2)
                status = _status(port)
        finally:
            os.killpg(app.pid, signal.SIGTERM)
            app.wait(timeout=30)


def test_venv_without_its_module_names_the_package_to_install(tmp_path):
    """A python3 without venv/ensurepip (Debian without python3-venv) stops the set-up with the
    package to install, and no apt-get on the PATH to install it with."""
    (tmp_path / "scripts").mkdir()
    shutil.copy(ROOT / "scripts" / "venv.sh", tmp_path / "scripts")
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for tool in ("dirname", "id"):
        (bin_dir / tool).symlink_to(shutil.which(tool))
    fake_python = bin_dir / "python3"
    fake_python.write_text("#!/bin/sh\necho \"ModuleNotFoundError: No module named 'ensurepip'\" >&2\nexit 1\n")
    fake_python.chmod(0o755)
    result = subprocess.run(
        [shutil.which("bash"), "scripts/venv.sh"],
        cwd=tmp_path,
        env={"PATH": str(bin_dir)},
        capture_output=True,
        text=True,
    )
    assert result.returncode != 0
    assert "apt-get install python3-venv" in result.stderr
    assert not (tmp_path / ".venv").exists()


def _status(port: int) -> int | None:
    """The HTTP status of the page on the port, or None while nothing answers."""
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=5)
    try:
        connection.request("GET", "/")
        return connection.getresponse().status
    except OSError:
        return None
    finally:
        connection.close()
