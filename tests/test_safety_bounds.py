"""Every input is bounded (issue 23, defects 5-7): spelling repair in a word's length,
every stream (standard input, trace files, corpus files) in its size, ``--jobs`` by
the CPUs.  Each refusal is one error line and exit 2; the commands run in child
processes here so that their memory and time can be measured.

The map of the runs (the corpus is one sentence, "turn left", from (0,0) facing 90):

    (0,0) --blue-- (1,0)        position 1 at (0,0), a lamp at (1,0)
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import time
from pathlib import Path

import pytest

from marco_asp.cli import main
from marco_asp.language import spelling
from tiny_corpus import CORPUS, TINY_YAML, write_tiny

REPO = Path(__file__).resolve().parents[1]
#: the bounds of the issue's "must show": 10 s and 500 MB
SECONDS, MEGABYTES = 10.0, 500


def _bounded(args: list[str], stdin=None) -> tuple[int, str, float]:
    """Run ``marco-asp ARGS`` in a child limited to 500 MB of address space beyond what
    Python needs to start; (exit status, stderr, seconds)."""

    def limit():
        cap = (MEGABYTES + 1500) << 20  # nltk, clingo and numpy map ~1.3 GB at start
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))

    env = {**os.environ, "PYTHONPATH": str(REPO), "MARCO_ASP_MALLOC": "system"}
    t0 = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "marco_asp", *args],
        stdin=stdin,
        capture_output=True,
        text=True,
        env=env,
        timeout=60,
        preexec_fn=limit,
    )
    return done.returncode, done.stderr, time.perf_counter() - t0


def _peak_mb(args: list[str], stdin=None) -> float:
    """The peak resident memory of ``marco-asp ARGS`` in a child, in MB."""
    env = {**os.environ, "PYTHONPATH": str(REPO), "MARCO_ASP_MALLOC": "system"}
    code = (
        "import resource, subprocess, sys; "
        f"subprocess.run([sys.executable, '-m', 'marco_asp', *{args!r}], "
        "stdin=sys.stdin, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL); "
        "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024)"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], stdin=stdin, capture_output=True, text=True, env=env
    )
    return float(done.stdout.strip())


# -- 5: spelling repair ------------------------------------------------------------------


def test_a_word_past_the_length_bound_is_not_repaired_and_costs_nothing():
    repairer = spelling.SpellingRepairer(["lamp", "hallway"], is_real_word=lambda w: False)
    assert repairer.repair("hallwya") == "hallway"
    t0 = time.perf_counter()
    assert repairer.repair("lamp" * 1000) is None
    assert repairer.repair("l" * (spelling.MAX_REPAIR_LENGTH + 1)) is None
    assert time.perf_counter() - t0 < 1.0


def test_parse_of_a_4000_letter_word_is_quick_small_and_says_why():
    rc, err, took = _bounded(["parse", "go to the " + "lamp" * 1000])
    assert rc in (0, 1) and took < SECONDS, (rc, took, err[-300:])
    assert f"longer than {spelling.MAX_REPAIR_LENGTH} letters" in err
    assert max(len(line) for line in err.splitlines()) < 400  # the word is not echoed whole
    assert _peak_mb(["parse", "go to the " + "lamp" * 1000]) < MEGABYTES


# -- 6: streams --------------------------------------------------------------------------


def test_parse_of_an_endless_standard_input_stops_at_its_cap():
    with open("/dev/zero", "rb") as zero:
        rc, err, took = _bounded(["parse", "-"], stdin=zero)
    assert rc == 2 and took < SECONDS, (rc, took, err[-300:])
    assert err.startswith("marco-asp: error: standard input: larger than") and err.count("\n") == 1
    with open("/dev/zero", "rb") as zero:
        assert _peak_mb(["parse", "-"], stdin=zero) < MEGABYTES


def test_render_of_an_endless_trace_file_stops_at_its_cap(tmp_path):
    (tmp_path / "tiny.yaml").write_text(TINY_YAML, encoding="utf-8")
    argv = ["render", "--map", str(tmp_path / "tiny.yaml"), "--trace-file", "/dev/zero"]
    rc, err, took = _bounded(argv + ["-o", str(tmp_path / "out.svg")])
    assert rc == 2 and took < SECONDS and "trace file" in err, err
    assert not (tmp_path / "out.svg").exists()


def test_a_trace_file_over_its_cap_is_refused_before_drawing(tmp_path, capsys):
    from marco_asp.io.limits import MAX_BYTES

    (tmp_path / "tiny.yaml").write_text(TINY_YAML, encoding="utf-8")
    big = tmp_path / "big.trace"
    line = "0,0,90;1,0,90;0,0,270\n"
    big.write_text(line * (MAX_BYTES["trace"] // len(line) + 1), encoding="utf-8")
    argv = ["render", "--map", str(tmp_path / "tiny.yaml"), "--trace-file", str(big)]
    assert main(argv + ["-o", str(tmp_path / "out.svg")]) == 2
    assert "allowed for a trace file" in capsys.readouterr().err
    assert not (tmp_path / "out.svg").exists()


def test_a_corpus_on_standard_input_is_read_up_to_its_cap(tmp_path, monkeypatch, capsys):
    import io

    from marco_asp.io import limits

    (tmp_path / "tiny.yaml").write_text(TINY_YAML, encoding="utf-8")
    monkeypatch.setitem(limits.MAX_BYTES, "corpus", 64)
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(CORPUS.encode() * 2)))
    assert main(["coverage", "-"]) == 2
    assert "standard input: larger than" in capsys.readouterr().err


# -- 7: --jobs ---------------------------------------------------------------------------


def test_jobs_is_capped_by_the_cpus_with_a_note(tmp_path, monkeypatch, capsys):
    from marco_asp.experiments import evaluation

    corpus = write_tiny(tmp_path)
    asked = []
    real = evaluation.evaluate_files

    def spy(*args, **kwargs):
        asked.append(kwargs["jobs"])
        return real(*args, **{**kwargs, "jobs": 1})

    monkeypatch.setattr("marco_asp.cli.commands.evaluate.evaluate_files", spy)
    assert main(["evaluate", str(corpus), "--maps", str(tmp_path), "--jobs", "10000"]) == 0
    cpus = len(os.sched_getaffinity(0))
    assert asked == [cpus]
    assert f"--jobs 10000: using {cpus}" in capsys.readouterr().err


@pytest.mark.parametrize("jobs", ["0", "-3"])
def test_jobs_below_one_is_an_error(tmp_path, capsys, jobs):
    corpus = write_tiny(tmp_path)
    assert main(["evaluate", str(corpus), "--maps", str(tmp_path), "--jobs", jobs]) == 2
    assert "--jobs must be at least 1" in capsys.readouterr().err
