"""--cluster: the runs on a Dask LocalCluster (2 workers on 127.0.0.1) give the items of
a local run, and a worker killed mid-run costs retries, not results."""

from __future__ import annotations

import json
import os
import signal
import threading
import time

import distributed  # the test extra installs it (as the [cluster] extra does)
import pytest

from marco_asp.cli import main
from marco_asp.evaluation import evaluate_files

#: single sentences with unknown start heading run four times each: enough batches
LIMIT = 3


def _comparable(items):
    """Items without the timings (ms per run, the planner's *_ms), which differ between
    any two runs; everything else must be identical."""
    out = []
    for it in items:
        runs = [{k: ({dk: dv for dk, dv in v.items() if not dk.endswith("_ms")}
                     if k == "details" else v) for k, v in r.items() if k != "ms"}
                for r in it["runs"]]
        out.append({**it, "runs": runs})
    return json.loads(json.dumps(out))


@pytest.fixture(scope="module")
def corpus_file(corpus_dir):
    return str(corpus_dir / "sail" / "SingleSentence.grid.xml")


@pytest.fixture(scope="module")
def local_items(corpus_file, maps_dir):
    report = evaluate_files([corpus_file], str(maps_dir), follower="asp",
                            options={"cache": False}, jobs=1, limit=LIMIT)
    return _comparable(report["items"])


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address="127.0.0.1:0",
                                  silence_logs=50) as lc, distributed.Client(lc) as client:
        yield lc, client


def test_evaluate_on_a_cluster_gives_the_local_items(tmp_path, cluster, corpus_file, maps_dir,
                                                     local_items, monkeypatch, capsys):
    lc, _client = cluster
    monkeypatch.setenv("MARCO_ASP_CACHE", "off")
    out = tmp_path / "c.json"
    rc = main(["evaluate", corpus_file, "--maps", str(maps_dir), "--follower", "asp",
               "--limit", str(LIMIT), "--cluster", lc.scheduler_address, "--json", str(out)])
    assert rc == 0
    report = json.loads(out.read_text())
    assert _comparable(report["items"]) == local_items
    assert report["cluster"]["workers"] == 2 and report["cluster"]["retried_runs"] == 0
    assert f"cluster {lc.scheduler_address}: 2 workers" in capsys.readouterr().out


def test_a_worker_killed_mid_run_loses_no_result(cluster, corpus_file, maps_dir, local_items):
    lc, client = cluster
    pids = client.run(os.getpid)
    killed = []

    def kill_a_busy_worker():
        # wait until a worker is running one of the evaluation's batches, then kill it
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not killed:
            for address, keys in client.processing().items():
                if any(str(k).startswith("marco-") and not str(k).endswith("-inputs")
                       for k in keys) and address in pids:
                    os.kill(pids[address], signal.SIGKILL)
                    killed.append(address)
                    return
            time.sleep(0.05)

    killer = threading.Thread(target=kill_a_busy_worker, daemon=True)
    killer.start()
    report = evaluate_files([corpus_file], str(maps_dir), follower="asp",
                            options={"cache": False}, limit=LIMIT,
                            cluster=lc.scheduler_address)
    killer.join(5)
    assert killed, "no worker was busy with the evaluation"
    assert _comparable(report["items"]) == local_items
    c = report["cluster"]
    assert c["lost_workers"] >= 1 and c["retried_batches"] >= 1 and c["retried_runs"] >= 1


def test_bad_cluster_addresses_are_one_line(corpus_file, maps_dir, capsys):
    assert main(["evaluate", corpus_file, "--maps", str(maps_dir), "--limit", "1",
                 "--cluster", "local:0"]) == 2
    assert "needs at least one worker" in capsys.readouterr().err
