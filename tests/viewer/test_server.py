"""The server over real HTTP on 127.0.0.1: pages, frames on demand, refused paths, and the
command line's one-line errors."""

import http.client
import json
import socket

import pytest
from typer.testing import CliRunner

from spqr.cli import app
from spqr.viewer import ViewerError, ViewerServer


def get(server: ViewerServer, path: str) -> tuple[int, bytes]:
    """A raw GET: the path goes out exactly as written (no client-side normalising)."""
    conn = http.client.HTTPConnection("127.0.0.1", server.server_address[1], timeout=10)
    conn.request("GET", path)
    response = conn.getresponse()
    body = response.read()
    conn.close()
    return response.status, body


def test_it_listens_on_localhost_only_and_prints_a_page_url(replay_server):
    assert replay_server.server_address[0] == "127.0.0.1"
    assert replay_server.url.startswith("http://127.0.0.1:") and replay_server.url.endswith("/index.html")


def test_pages_and_their_scripts_are_served(replay_server):
    for path, kind in (("/", b"<canvas"), ("/index.html", b"<canvas"), ("/match.js", b"import"),
                       ("/style.css", b"body"), ("/plan.html", b"<svg")):
        status, body = get(replay_server, path)
        assert status == 200 and kind in body, path


def test_frames_come_by_range_and_the_match_description_with_the_events(replay_server):
    status, body = get(replay_server, "/api/match")
    meta = json.loads(body)
    assert status == 200 and meta["frames"] == replay_server.match.count() and not meta["truncated"]
    status, body = get(replay_server, "/api/frames?start=5&count=2")
    assert [f["frame"] for f in json.loads(body)] == [5, 6]
    assert get(replay_server, "/api/frames?start=x")[0] == 400
    assert get(replay_server, "/api/plan")[0] == 404


@pytest.mark.parametrize("path", [
    "/../../../../etc/passwd", "/%2e%2e/%2e%2e/pyproject.toml", "/..%2f..%2fserver.py",
    "/static/../server.py", "/%2e%2e%2fserver.py", "//etc/passwd", "/./index.html",
    "/..\\server.py", "/%00index.html", "/does-not-exist.js",
])
def test_paths_outside_the_static_folder_are_refused(replay_server, path):
    status, body = get(replay_server, path)
    assert status == 404 and body == b"not found\n"


def test_requests_for_another_host_name_are_refused(replay_server):
    port = replay_server.server_address[1]
    for host, status in ((f"localhost:{port}", 200), (f"evil.example:{port}", 403), ("", 403)):
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
        conn.putrequest("GET", "/api/match", skip_host=True)
        if host:
            conn.putheader("Host", host)
        conn.endheaders()
        assert conn.getresponse().status == status, host
        conn.close()


def test_a_port_in_use_is_named_with_what_to_do():
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        with pytest.raises(ViewerError, match=f"port {port} is in use.*--port"):
            ViewerServer(port=port)


def test_a_browser_gone_mid_request_prints_nothing_other_errors_still_do(capsys):
    """A reset connection's traceback used to reach the terminal (and, from a server thread
    of an earlier test, another test's captured output)."""
    server = ViewerServer()
    try:
        with socket.create_connection(server.server_address):
            request, address = server.get_request()
            for error in (ConnectionResetError(104, "reset by peer"), ValueError("a defect")):
                try:
                    raise error
                except Exception:
                    server.handle_error(request, address)
            request.close()
    finally:
        server.server_close()
    printed = capsys.readouterr().err
    assert "ValueError: a defect" in printed
    assert "ConnectionResetError" not in printed


def one_line_error(args: list[str]) -> str:
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2, result.output
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:"), result.output
    return lines[0]


def test_view_of_a_missing_replay_is_one_line_and_exit_2(tmp_path):
    assert "no such replay" in one_line_error(["view", str(tmp_path / "missing.jsonl.gz")])


def test_view_of_a_garbage_file_is_one_line_and_exit_2(tmp_path):
    bad = tmp_path / "bad.jsonl.gz"
    bad.write_bytes(b"\x1f\x8b not really gzip")
    assert "corrupt replay" in one_line_error(["view", str(bad)])


def test_view_on_a_port_in_use_is_one_line_and_exit_2(replay_path):
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        assert "in use" in one_line_error(["view", str(replay_path), "--port", str(port)])


def test_a_plan_log_without_its_pnml_or_with_another_is_one_line(interrupt_log, pnp_data):
    assert "--plan" in one_line_error(["view", str(interrupt_log)])
    assert "does not match" in one_line_error(["view", str(interrupt_log), "--plan",
                                               str(pnp_data / "sequence.pnml")])


def test_spqr_view_prints_its_url_serves_the_page_and_stops_on_ctrl_c(replay_path):
    import os
    import signal
    import subprocess
    import sys
    import urllib.request
    from pathlib import Path

    spqr = Path(sys.executable).parent / "spqr"
    proc = subprocess.Popen([str(spqr), "view", str(replay_path), "--port", "0"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env={**os.environ, "COLUMNS": "200"})
    try:
        line = proc.stdout.readline()
        assert line.startswith("viewer at http://127.0.0.1:"), line
        url = line.split()[2]
        assert b"<canvas" in urllib.request.urlopen(url, timeout=10).read()
        meta = json.load(urllib.request.urlopen(url.replace("index.html", "api/match"), timeout=10))
        assert meta["name"] == replay_path.name
    finally:
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=30)
    assert proc.returncode == 0, out


def test_a_match_plan_log_opens_on_the_teams_plans_without_plan_options(tmp_path):
    from spqr.experiments.match import Match, MatchConfig
    from spqr.viewer.app import open_viewer

    logs = tmp_path / "plans"
    Match(MatchConfig(seed=2, half_duration=5.0, halves=1, teams=("spqr", "baseline"),
                      plan_logs=logs)).run()
    server = open_viewer(logs / "red2.pnp.jsonl", [], 0, print)
    try:
        assert {p["plan"] for p in server.plan["plans"]} <= {"striker", "supporter", "goalkeeper"}
        assert server.plan["plans"] and not server.plan["without_pnml"]
    finally:
        server.server_close()
