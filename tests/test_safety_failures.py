"""Failures are reported honestly, never as 0% or a hang: a damaged or unwritable
result cache, a broken rules folder, an unsatisfiable world, a bad time limit, a killed
evaluation.  The map:

    (0,0) --blue-- (1,0)        position 1 at (0,0), a lamp at (1,0)

and the corpus one sentence, "turn left", from (0,0) facing 90: the gold pose (0,0,0).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from marco_asp import ASP_DIR
from marco_asp.cli import main
from tiny_corpus import CORPUS, TINY_YAML


@pytest.fixture
def tiny(tmp_path):
    (tmp_path / "tiny.yaml").write_text(TINY_YAML, encoding="utf-8")
    corpus = tmp_path / "SingleSentence.tiny.xml"
    corpus.write_text(CORPUS, encoding="utf-8")
    return tmp_path, corpus


def _evaluate(folder: Path, corpus: Path, *extra) -> dict:
    out = folder / "r.json"
    assert (
        main(
            [
                "evaluate",
                str(corpus),
                "--maps",
                str(folder),
                "--follower",
                "asp",
                "--jobs",
                "1",
                "--json",
                str(out),
                *extra,
            ]
        )
        == 0
    )
    return json.loads(out.read_text(encoding="utf-8"))


def _success(report: dict) -> float:
    return next(r["success"] for r in report["summary"] if r["map"] == "all")


def _one_error_line(capsys) -> str:
    """The one error line on stderr (notes such as "--rules: X replaces ..." may precede it)."""
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if not ln.startswith("note: ")]
    assert len(lines) == 1 and lines[0].startswith("marco-asp: error: "), err
    return lines[0]


# -- 4: the cache is an optimisation ----------------------------------------------------


def test_cache_entries_rewritten_as_empty_objects_are_misses_and_are_repaired(tiny, monkeypatch):
    folder, corpus = tiny
    cache = folder / "cache"
    monkeypatch.setenv("MARCO_ASP_CACHE", str(cache))
    assert _success(_evaluate(folder, corpus)) == 1.0
    entries = list(cache.glob("??/*.json"))
    assert entries
    for e in entries:
        e.write_text("{}", encoding="utf-8")
    report = _evaluate(folder, corpus)
    assert _success(report) == 1.0
    assert all(r["error"] is None for it in report["items"] for r in it["runs"])
    for e in entries:  # repaired: a whole outcome again
        assert "final" in json.loads(e.read_text(encoding="utf-8"))["value"]


def test_a_cache_folder_that_is_a_regular_file_gives_one_warning(tiny, monkeypatch, capsys):
    folder, corpus = tiny
    blocker = folder / "not-a-folder"
    blocker.write_text("x", encoding="utf-8")
    monkeypatch.setenv("MARCO_ASP_CACHE", str(blocker))
    assert _success(_evaluate(folder, corpus)) == 1.0
    err = capsys.readouterr().err
    assert err.count("warning: result cache") == 1, err
    assert blocker.read_text(encoding="utf-8") == "x"


def test_a_full_disk_under_the_cache_is_a_warning_and_the_run_goes_on(tiny, monkeypatch, capsys):
    from marco_asp.errors import MarcoError
    from marco_asp.followers import cache as cache_module

    folder, corpus = tiny
    monkeypatch.setenv("MARCO_ASP_CACHE", str(folder / "cache"))

    def full(self, key, data):
        raise MarcoError(f"{key}: cannot write: No space left on device")

    monkeypatch.setattr(cache_module.ResultCache, "_store", full)
    monkeypatch.setattr(cache_module, "_WARNED", set())
    assert _success(_evaluate(folder, corpus)) == 1.0
    err = capsys.readouterr().err
    assert err.count("No space left on device") == 1, err


# -- 6: broken rules stop the command before the first run ------------------------------


@pytest.mark.parametrize(
    "files, message",
    [
        ({"prefer.lp": "a :- b.\nfoo(X :- .\n"}, "prefer.lp: line 2"),
        ({"variants.yaml": "full:\n  modules: 5\n"}, "modules must be a list"),
        (
            {"world.lp": (ASP_DIR / "world.lp").read_text(encoding="utf-8") + "\n:- place(P).\n"},
            "unsatisfiable",
        ),
    ],
)
@pytest.mark.parametrize("command", ["evaluate", "ablate"])
def test_a_broken_rules_folder_is_one_error_before_the_first_run(
    tiny, capsys, files, message, command
):
    folder, corpus = tiny
    rules = folder / "rules"
    rules.mkdir()
    for name, text in files.items():
        (rules / name).write_text(text, encoding="utf-8")
    argv = [
        command,
        str(corpus),
        "--maps",
        str(folder),
        "--rules",
        str(rules),
        "--jobs",
        "1",
        "--json",
        str(folder / "out.json"),
    ]
    if command == "evaluate":
        argv += ["--follower", "asp"]
    else:
        argv += ["--variants", "full"]
    assert main(argv) == 2
    assert message in _one_error_line(capsys)
    assert not (folder / "out.json").exists()


def test_ablate_checks_every_variant_before_running_the_first(tiny, capsys, monkeypatch):
    from marco_asp.experiments import runs

    def run_one(*args, **kwargs):
        raise AssertionError("a run started before every variant was checked")

    monkeypatch.setattr(runs, "run_one", run_one)
    folder, corpus = tiny
    rules = folder / "rules"
    rules.mkdir()
    (rules / "variants.yaml").write_text(
        "late:\n  modules: [world, perception, missing]\n", encoding="utf-8"
    )
    assert (
        main(
            [
                "ablate",
                str(corpus),
                "--maps",
                str(folder),
                "--rules",
                str(rules),
                "--variants",
                "full,late",
                "--jobs",
                "1",
            ]
        )
        == 2
    )
    err = _one_error_line(capsys)
    assert "missing" in err and "variant full" not in err


def test_an_unsatisfiable_static_world_is_an_error_for_follow(tiny, capsys):
    folder, _ = tiny
    rules = folder / "rules"
    rules.mkdir()
    (rules / "perception.lp").write_text(
        (ASP_DIR / "perception.lp").read_text(encoding="utf-8") + "\n:- heading(H).\n",
        encoding="utf-8",
    )
    assert (
        main(
            [
                "follow",
                "--map",
                str(folder / "tiny.yaml"),
                "--start",
                "1",
                "--heading",
                "90",
                "--rules",
                str(rules),
                "turn left",
            ]
        )
        == 2
    )
    assert "world is unsatisfiable" in _one_error_line(capsys)


# -- 8: time limits ------------------------------------------------------------------


@pytest.mark.parametrize("value", ["-1", "0", "nan", "inf", "-inf"])
@pytest.mark.parametrize("command", ["follow", "evaluate"])
def test_the_time_limit_must_be_positive_and_finite(tiny, capsys, value, command):
    folder, corpus = tiny
    if command == "follow":
        argv = ["follow", "--map", str(folder / "tiny.yaml"), "--start", "1", "turn left"]
    else:
        argv = [
            "evaluate",
            str(corpus),
            "--maps",
            str(folder),
            "--follower",
            "asp",
            "--json",
            str(folder / "r.json"),
        ]
    assert main(argv + [f"--time-limit={value}"]) == 2
    assert "--time-limit must be a positive number" in _one_error_line(capsys)
    assert not (folder / "r.json").exists()


# -- 12: workers end with their parent ------------------------------------------------


def _children(pid: int) -> set[int]:
    kids = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                kids.add(int(entry.name))
    return kids


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="needs /proc")
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL])
def test_killing_evaluate_ends_its_pool_workers(tmp_path, sig):
    import marco_asp

    (tmp_path / "tiny.yaml").write_text(TINY_YAML, encoding="utf-8")
    corpus = tmp_path / "SingleSentence.tiny.xml"
    # enough runs that the pool is still busy when the kill comes
    corpus.write_text(
        "<examples>"
        + "".join(
            f'<example id="1-{i}" map="tiny"><instruction>turn left {"and turn right " * (i % 7)}'
            "</instruction><path>[(0, 0, -1), (0, 0, 0)]</path></example>"
            for i in range(400)
        )
        + "</examples>",
        encoding="utf-8",
    )
    env = {
        **os.environ,
        "MARCO_ASP_CACHE": "off",
        "PYTHONPATH": str(Path(marco_asp.__file__).resolve().parents[1]),
    }
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "marco_asp.cli",
            "evaluate",
            str(corpus),
            "--maps",
            str(tmp_path),
            "--follower",
            "asp",
            "--jobs",
            "2",
        ],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        env=env,
    )
    try:
        deadline = time.monotonic() + 60
        workers: set[int] = set()
        while len(workers) < 2 and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.2)
            workers = _children(proc.pid)
        assert len(workers) >= 2, "the pool did not start"
        time.sleep(1.0)  # let the workers get busy
        proc.send_signal(sig)
        proc.wait(10)
        deadline = time.monotonic() + 5
        while any(_alive(w) for w in workers) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not any(_alive(w) for w in workers), "pool workers outlived evaluate"
        err = proc.stderr.read().decode()
        assert "Traceback" not in err, err[-2000:]
        if sig == signal.SIGTERM:
            assert proc.returncode == 143, (proc.returncode, err[-500:])
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
