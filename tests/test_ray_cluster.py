"""Many machines, one store: an exploration on a Ray cluster of two nodes (both on this machine) writes
to one PostgreSQL store, goes on when a node is lost, and --resume after the loss finishes it."""

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

import pytest
from typer.testing import CliRunner

from semplan.cli import app
from semplan.experiment import Spec, explore

EXAMPLES = Path(__file__).parent.parent / "examples"
SEMSPEC = EXAMPLES / "set-table-for-four-tray.semspec"
RAY = Path(sys.executable).parent / "ray"
POSTGRES = os.environ.get("SEMPLAN_TEST_POSTGRES")
RUNS = 160   # enough that a quiet machine is still exploring when the second node is lost
runner = CliRunner()

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(not POSTGRES, reason="set SEMPLAN_TEST_POSTGRES to a PostgreSQL URL (.ci/run does)"),
    pytest.mark.skipif(not RAY.exists(), reason="no ray command here: pip install 'semplan[ray]'"),
]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_node(args: list[str], log: Path) -> subprocess.Popen:
    """``ray start ... --block`` in a process group of its own (ended, with the node, by killing it)."""
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    return subprocess.Popen([str(RAY), "start", *args, "--num-cpus", "1", "--disable-usage-stats", "--block"],
                            stdout=log.open("w"), stderr=subprocess.STDOUT, env=env, start_new_session=True)


def stop_node(node: subprocess.Popen) -> None:
    """End a node's every process (its group): politely, then not."""
    for sig, wait in ((signal.SIGTERM, 15), (signal.SIGKILL, 10)):
        try:
            os.killpg(node.pid, sig)
        except ProcessLookupError:
            return
        try:
            node.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            continue
        if sig == signal.SIGTERM:   # the group may outlive its leader
            try:
                os.killpg(node.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        return


def alive_nodes(address: str) -> int:
    code = (f"import ray; ray.init(address={address!r}, log_to_driver=False); "
            "print(sum(1 for n in ray.nodes() if n['Alive'])); ray.shutdown()")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    return int(done.stdout.strip().splitlines()[-1]) if done.returncode == 0 and done.stdout.strip() else 0


@pytest.fixture
def cluster():
    """A head node and a second node, each of one CPU, with a temporary directory of their own (so no
    other Ray program on this machine finds them); both stopped at the end, whatever happened."""
    folder = Path(tempfile.mkdtemp(prefix="sray-", dir="/tmp"))   # short: Ray's socket paths must be
    port = free_port()
    head = start_node(["--head", "--port", str(port), "--include-dashboard", "false", "--temp-dir",
                       str(folder / "t")], folder / "head.log")
    nodes = [head]
    try:
        address = f"127.0.0.1:{port}"
        deadline = time.monotonic() + 90
        while not (folder / "t" / "ray_current_cluster").exists():
            assert head.poll() is None and time.monotonic() < deadline, (folder / "head.log").read_text()[-2000:]
            time.sleep(0.5)
        second = start_node(["--address", address], folder / "second.log")
        nodes.append(second)
        while alive_nodes(address) < 2:
            assert second.poll() is None and time.monotonic() < deadline + 60, (folder / "second.log").read_text()
            time.sleep(1)
        yield address, second
    finally:
        for node in reversed(nodes):
            stop_node(node)
        shutil.rmtree(folder, ignore_errors=True)


@pytest.fixture
def postgres():
    """A schema of its own in the test database (other tests' tables never meet this one's), dropped after."""
    from sqlalchemy import create_engine, text

    schema = f"semplan_store_{uuid.uuid4().hex[:10]}"
    engine = create_engine(POSTGRES)
    with engine.begin() as conn:
        conn.execute(text(f"CREATE SCHEMA {schema}"))
    try:
        yield f"{POSTGRES}{'&' if '?' in POSTGRES else '?'}options=-csearch_path%3D{schema}"
    finally:
        with engine.begin() as conn:
            conn.execute(text(f"DROP SCHEMA {schema} CASCADE"))
        engine.dispose()


def stored(url: str, sql: str) -> list[dict]:
    result = runner.invoke(app, ["query", "--db", url, sql, "--json", "--limit", "100000"])
    assert result.exit_code == 0, result.stderr
    return json.loads(result.stdout)


def run_count(url: str) -> int:
    """The runs stored so far (none before the exploration has made the store)."""
    result = runner.invoke(app, ["query", "--db", url, "SELECT COUNT(*) AS n FROM runs", "--json"])
    return json.loads(result.stdout)[0]["n"] if result.exit_code == 0 else 0


def wait_for_runs(url: str, count: int, process: subprocess.Popen, seconds: float = 240) -> None:
    deadline = time.monotonic() + seconds
    while run_count(url) < count:
        # an exploration that ended between the count and this look has stored all it will
        assert process.poll() is None or run_count(url) >= count, process.stderr.read() if process.stderr else ""
        assert time.monotonic() < deadline, "the exploration did not store its runs in time"
        time.sleep(0.5)


def test_two_nodes_one_postgresql_store_a_lost_node_and_resume(cluster, postgres, tmp_path):
    address, second = cluster
    command = [sys.executable, "-m", "semplan", "explore", "-f", str(SEMSPEC), "--runs", str(RUNS), "--workers", "2",
               "--executor", "ray", "--ray-address", address, "--db", postgres, "--name", "two-nodes", "--json"]
    exploring = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                 env={**os.environ, "RAY_USAGE_STATS_ENABLED": "0"})
    try:
        wait_for_runs(postgres, 4, exploring)
        stop_node(second)                       # a machine is lost in the middle of the exploration
        before = stored(postgres, "SELECT COUNT(*) AS n FROM runs")[0]["n"]
        wait_for_runs(postgres, before + 2, exploring)   # the head's worker goes on
        exploring.send_signal(signal.SIGTERM)   # and the exploration is stopped before its end
        exploring.wait(timeout=120)
    finally:
        if exploring.poll() is None:
            exploring.kill()
            exploring.wait()
    assert exploring.returncode in (0, 130), exploring.stderr.read()
    stopped = stored(postgres, "SELECT COUNT(*) AS n FROM runs")[0]["n"]
    assert before + 2 <= stopped
    resumed = subprocess.run(command[:-3] + ["--resume", "two-nodes", "--json"], capture_output=True, text=True,
                             timeout=600, env={**os.environ, "RAY_USAGE_STATS_ENABLED": "0"})
    assert resumed.returncode == 0, resumed.stderr
    assert json.loads(resumed.stdout)["runs"] == RUNS
    runs = stored(postgres, "SELECT seed, status, distance, pattern FROM runs ORDER BY seed")
    assert [r["seed"] for r in runs] == list(range(RUNS)) and all(r["status"] in ("ok", "failed") for r in runs)
    # the same figures as the local pool's for the same seeds, and every tree readable through the view
    local = explore(Spec(SEMSPEC.read_text(), "semspec"), RUNS, workers=1, db=f"sqlite:///{tmp_path / 'local.sqlite'}")
    assert [(r["seed"], r["distance"], r["pattern"]) for r in local.rows] == \
        [(r["seed"], r["distance"], r["pattern"]) for r in runs]
    trees = stored(postgres, "SELECT run_id, COUNT(*) AS nodes FROM tasks GROUP BY run_id")
    assert len(trees) == RUNS and all(t["nodes"] > 10 for t in trees)
