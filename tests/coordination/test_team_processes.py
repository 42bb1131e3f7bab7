"""Four robot processes on real UDP ports (team port + number): roles, and a killed robot's
role taken over. Bounded waits only; no timing is asserted."""

import json
import socket
import subprocess
import sys
import time

import pytest
from team_helpers import SPOTS

PLAYERS = (1, 2, 3, 4)


def free_team_port() -> int:
    """A base port whose next four ports are free on 127.0.0.1 now."""
    for base in range(23000, 60000, 97):
        sockets = []
        try:
            for p in PLAYERS:
                s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
                sockets.append(s)
                s.bind(("127.0.0.1", base + p))
            return base
        except OSError:
            continue
        finally:
            for s in sockets:
                s.close()
    pytest.skip("no four consecutive free UDP ports")


@pytest.fixture
def robots():
    port, epoch = free_team_port(), time.time()
    procs = {p: subprocess.Popen(
        [sys.executable, "-m", "spqr.coordination.udp_robot", "--player", str(p),
         "--team-port", str(port), "--at", *map(str, SPOTS[p]), "--seconds", "60",
         "--epoch", str(epoch)], stdout=subprocess.PIPE, text=True) for p in PLAYERS}
    try:
        for proc in procs.values():
            assert proc.stdout.readline().strip() == "ready"
        yield procs
    finally:
        for proc in procs.values():
            proc.kill()
            proc.wait(timeout=10)
            proc.stdout.close()


def finish(procs) -> dict[int, dict]:
    for proc in procs.values():
        proc.terminate()
    return {p: json.loads(proc.stdout.readline()) for p, proc in procs.items()}


def test_four_robot_processes_agree_and_a_killed_one_is_replaced(robots):
    time.sleep(3.0)
    striker_process = robots.pop(2)
    striker_process.kill()
    time.sleep(2.5)
    final = finish(robots)
    roles = {p: r["role"] for p, r in final.items()}
    assert roles[1] == "goalkeeper" and sorted(roles.values()) == ["defender", "goalkeeper", "striker"]
    assert 2 not in {p for p, _ in final[1]["team_roles"]}
    assert all(r["team_roles"] == final[1]["team_roles"] for r in final.values())
    assert all(r["accepted"] > 20 for r in final.values())
