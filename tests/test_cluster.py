"""--cluster: the runs on a Dask LocalCluster (2 workers on 127.0.0.1) give the items of
a local run, and a worker killed mid-run costs retries, not results."""

from __future__ import annotations

import json
import os
import signal
import threading
import time
from pathlib import Path

import distributed  # the test extra installs it (as the [cluster] extra does)
import pytest

from marco_asp.cli import main
from marco_asp.experiments.evaluation import evaluate_files
from run_items import comparable as _comparable

#: single sentences with unknown start heading run four times each: enough batches
LIMIT = 3


@pytest.fixture(scope="module")
def corpus_file(corpus_dir):
    return str(corpus_dir / "sail" / "SingleSentence.grid.xml")


@pytest.fixture(scope="module")
def local_items(corpus_file, maps_dir):
    report = evaluate_files(
        [corpus_file], str(maps_dir), follower="asp", config={"cache": False}, jobs=1, limit=LIMIT
    )
    return _comparable(report["items"])


@pytest.fixture(scope="module")
def cluster():
    from marco_asp.experiments.cluster import _local_cluster

    # the LocalCluster that --cluster local:2 starts (forkserver workers, quiet settings)
    with _local_cluster(distributed, 2) as lc, distributed.Client(lc) as client:
        yield lc, client


def test_evaluate_on_a_cluster_gives_the_local_items(
    tmp_path, cluster, corpus_file, maps_dir, local_items, monkeypatch, capsys
):
    lc, _client = cluster
    monkeypatch.setenv("MARCO_ASP_CACHE", "off")
    out = tmp_path / "c.json"
    rc = main(
        [
            "evaluate",
            corpus_file,
            "--maps",
            str(maps_dir),
            "--follower",
            "asp",
            "--limit",
            str(LIMIT),
            "--cluster",
            lc.scheduler_address,
            "--json",
            str(out),
        ]
    )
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
                if any(str(k).startswith("marco-runs-") for k in keys) and address in pids:
                    os.kill(pids[address], signal.SIGKILL)
                    killed.append(address)
                    return
            time.sleep(0.05)

    killer = threading.Thread(target=kill_a_busy_worker, daemon=True)
    killer.start()
    report = evaluate_files(
        [corpus_file],
        str(maps_dir),
        follower="asp",
        config={"cache": False},
        limit=LIMIT,
        cluster=lc.scheduler_address,
    )
    killer.join(5)
    assert killed, "no worker was busy with the evaluation"
    assert _comparable(report["items"]) == local_items
    c = report["cluster"]
    assert c["lost_workers"] >= 1 and c["retried_batches"] >= 1 and c["retried_runs"] >= 1


def test_bad_cluster_addresses_are_one_line(corpus_file, maps_dir, capsys):
    assert (
        main(
            [
                "evaluate",
                corpus_file,
                "--maps",
                str(maps_dir),
                "--limit",
                "1",
                "--cluster",
                "local:0",
            ]
        )
        == 2
    )
    assert "needs at least one worker" in capsys.readouterr().err


# -- a scheduler and workers started with Dask's own commands, as the README says --------

#: an invented hypothesis, as a user would write it in a copy of a shipped module: a walk
#: never ends at the place it started from (it changes the turn-only sentences' runs)
HYPOTHESIS = "\n% a walk never ends at its start place\n:- final(P,_), start(P,_).\n"


def _wait_for_file(path, proc, what):
    # a generous deadline for start-up on a loaded machine; it times nothing we assert
    deadline = time.monotonic() + 180
    while not path.exists():
        if proc.poll() is not None or time.monotonic() > deadline:
            pytest.fail(f"{what} did not start (exit {proc.poll()}): {proc.stderr.read()[-2000:]}")
        time.sleep(0.2)


@pytest.fixture(scope="module")
def dask_commands(tmp_path_factory):
    """``dask scheduler`` and ``dask worker --nworkers 2 --nthreads 1`` as subprocesses on
    the loopback address, each in a folder of its own (not the client's working folder),
    importing this checkout's marco_asp."""
    import subprocess
    import sys

    import marco_asp

    home = tmp_path_factory.mktemp("dask")
    env = {
        **os.environ,
        "PYTHONPATH": str(Path(marco_asp.__file__).resolve().parent.parent),
        "MARCO_ASP_CACHE": "off",
        "TMPDIR": str(home),
    }  # where workers rebuild --rules
    dask = [sys.executable, "-m", "dask"]
    scheduler_file = home / "scheduler.json"
    scheduler = subprocess.Popen(
        dask
        + [
            "scheduler",
            "--host",
            "127.0.0.1",
            "--port",
            "0",
            "--no-dashboard",
            "--scheduler-file",
            str(scheduler_file),
        ],
        cwd=home,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    workers = None
    try:
        _wait_for_file(scheduler_file, scheduler, "dask scheduler")
        address = json.loads(scheduler_file.read_text())["address"]
        workers = subprocess.Popen(
            dask
            + [
                "worker",
                address,
                "--nworkers",
                "2",
                "--nthreads",
                "1",
                "--no-dashboard",
                "--local-directory",
                str(home / "workers"),
            ],
            cwd=home,
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        with distributed.Client(address) as client:
            client.wait_for_workers(2, timeout=180)
        yield address
    finally:
        for proc in (workers, scheduler):
            if proc is not None:
                proc.terminate()
                try:
                    proc.wait(60)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait()


def test_dask_commands_with_a_relative_rules_folder_give_the_local_items(
    dask_commands, tmp_path, corpus_file, maps_dir, local_items, monkeypatch
):
    """Remote workers run in their own folders: a --rules path relative to the client's
    folder still reaches them (its files are sent), and they use the edited module."""
    from marco_asp import ASP_DIR

    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MARCO_ASP_CACHE", "off")
    (tmp_path / "my_rules").mkdir()
    (tmp_path / "my_rules" / "prefer.lp").write_text(
        (ASP_DIR / "prefer.lp").read_text() + HYPOTHESIS
    )
    options = {"cache": False, "rules": "my_rules"}
    local = evaluate_files(
        [corpus_file], str(maps_dir), follower="asp", config=options, jobs=1, limit=LIMIT
    )
    assert _comparable(local["items"]) != local_items, "the edited module changed nothing"
    out = tmp_path / "c.json"
    rc = main(
        [
            "evaluate",
            corpus_file,
            "--maps",
            str(maps_dir),
            "--follower",
            "asp",
            "--limit",
            str(LIMIT),
            "--rules",
            "my_rules",
            "--cluster",
            dask_commands,
            "--json",
            str(out),
        ]
    )
    assert rc == 0
    report = json.loads(out.read_text())
    assert _comparable(report["items"]) == _comparable(local["items"])
    assert report["cluster"]["workers"] == 2


def test_the_files_of_path_options_are_sent_and_rebuilt(tmp_path, monkeypatch):
    import tempfile

    from marco_asp.experiments.cluster import pack_files, unpack_files
    from marco_asp.followers.config import FollowerConfig

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()

    rules = tmp_path / "rules"
    rules.mkdir()
    (rules / "prefer.lp").write_text("a.\n")
    (rules / "variants.yaml").write_text("mine:\n  base: full\n")
    (rules / "notes.txt").write_text("not a module")
    model = tmp_path / "tagger.crfsuite"
    model.write_bytes(b"\x00model")
    packed = pack_files(FollowerConfig(rules=str(rules), crf_model=str(model), mode="joint"))
    assert set(packed) == {"rules", "crf_model"}
    # a worker that sees the client's files at the client's paths uses them there
    here = unpack_files(FollowerConfig(rules="rules", crf_model="m", mode="joint"), packed)
    assert here == FollowerConfig(rules=str(rules), crf_model=str(model), mode="joint")
    # one that does not (the client's folder is gone, or holds other files) rebuilds them
    (rules / "prefer.lp").write_text("b.\n")
    model.unlink()
    options = unpack_files(FollowerConfig(rules="rules", crf_model="m", mode="joint"), packed)
    assert options.mode == "joint"
    rebuilt = Path(options.rules)
    assert rebuilt.parent == tmp_path / "tmp"
    assert sorted(p.name for p in rebuilt.iterdir()) == ["prefer.lp", "variants.yaml"]
    assert (rebuilt / "prefer.lp").read_text() == "a.\n"
    assert Path(options.crf_model).read_bytes() == b"\x00model"
    # the same contents again: the same folder, made once
    assert unpack_files(FollowerConfig(rules="x"), {"rules": packed["rules"]}).rules == str(rebuilt)


def test_a_worker_with_another_marco_asp_refuses_in_one_line(
    cluster, corpus_file, maps_dir, monkeypatch, capsys
):
    """The client's fingerprint says another clingo and no WordNet: the workers (this
    checkout) refuse their first batch, and evaluate ends in one line."""
    from marco_asp.experiments import cluster as cluster_module

    lc, _client = cluster
    other = {**cluster_module.fingerprint(), "clingo": "0.0.1", "WordNet": "elsewhere"}
    monkeypatch.setattr(cluster_module, "fingerprint", lambda: other)
    monkeypatch.setenv("MARCO_ASP_CACHE", "off")
    assert (
        main(
            [
                "evaluate",
                corpus_file,
                "--maps",
                str(maps_dir),
                "--follower",
                "asp",
                "--limit",
                "1",
                "--cluster",
                lc.scheduler_address,
            ]
        )
        == 2
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "another marco_asp than the client" in err[0]
    assert "differs: WordNet, clingo" in err[0]
