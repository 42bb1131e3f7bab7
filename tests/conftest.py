"""Project-wide test settings: every property test is derandomized, so runs are deterministic;
and one real local Ray cluster per test session for the `--ray` paths (gait search,
tournaments).

The cluster is `ray start --head --block` in its own process group, bound to 127.0.0.1 with a
per-session token; the finalizer stops it by that process's id (not `ray stop`, which would
stop every Ray instance of the user on the machine). Without Ray the cluster tests skip,
unless CI is set: there Ray is part of the dev extras and its absence fails.
"""

from __future__ import annotations

import importlib.util
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import pytest
from hypothesis import settings

settings.register_profile("spqr", derandomize=True, deadline=None, print_blob=True)
settings.load_profile("spqr")

HAVE_RAY = importlib.util.find_spec("ray") is not None


@pytest.fixture(scope="session")
def ray_installed() -> None:
    if HAVE_RAY:
        return
    if os.environ.get("CI"):
        pytest.fail("CI is set but Ray is not installed: `pip install -e '.[dev]'` installs "
                    "ray>=2.9 (the --ray paths of spqr must be tested in CI)")
    pytest.skip("Ray is not installed (pip install 'spqr[ray]'); CI is unset")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def listening(port: int) -> bool:
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=0.5):
            return True
    except OSError:
        return False


@dataclass
class Cluster:
    address: str
    env: dict[str, str]  # for drivers: the cluster's token, nothing about its loopback mode
    temp: Path
    session: int  # the session id of the head and of every process it starts (its workers)


@pytest.fixture(scope="session")
def ray_cluster(request, ray_installed) -> Cluster:
    ray_cli = Path(sys.executable).with_name("ray")
    if not ray_cli.exists():
        ray_cli = Path(shutil.which("ray") or "ray")
    temp = Path(tempfile.mkdtemp(prefix="spqr-ray-", dir="/tmp"))  # Ray's sockets: short path
    port = free_port()
    token = secrets.token_hex(32)
    base = {k: v for k, v in os.environ.items() if not k.startswith("RAY_")}
    base |= {"RAY_AUTH_TOKEN": token, "RAY_USAGE_STATS_ENABLED": "0"}
    log = (temp / "ray_start.log").open("w")
    head = subprocess.Popen(
        [str(ray_cli), "start", "--head", "--block", "--node-ip-address=127.0.0.1",
         f"--port={port}", "--num-cpus=2", "--include-dashboard=false",
         "--object-store-memory=100000000", f"--temp-dir={temp}", "--disable-usage-stats"],
        # Ray's loopback-only mode: the GCS, raylet and agents listen on 127.0.0.1 only.
        env=base | {"RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0"},
        stdout=log, stderr=subprocess.STDOUT, start_new_session=True)

    def stop() -> None:
        if head.poll() is None:
            head.terminate()  # `ray start --block` drains and stops the processes it started
            try:
                head.wait(45)
            except subprocess.TimeoutExpired:
                pass
        try:
            os.killpg(head.pid, signal.SIGKILL)  # whatever of its group is left
        except ProcessLookupError:
            pass
        head.wait()
        log.close()
        shutil.rmtree(temp, ignore_errors=True)

    request.addfinalizer(stop)
    deadline = time.monotonic() + 60
    while "Ray runtime started" not in (temp / "ray_start.log").read_text():
        if head.poll() is not None or time.monotonic() > deadline:
            pytest.fail("ray start failed:\n" + (temp / "ray_start.log").read_text()[-3000:])
        time.sleep(0.2)
    assert listening(port)
    return Cluster(f"127.0.0.1:{port}", base, temp, head.pid)
