"""The coverage command over the development corpus and a missing file."""

import json
import subprocess
import sys


def test_coverage_json_on_single_sentences(tmp_path, corpus_dir):
    sail = corpus_dir / "sail"
    out_json = tmp_path / "c.json"
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "marco_asp.cli",
            "coverage",
            str(sail / "SingleSentence.grid.xml"),
            str(sail / "SingleSentence.l.xml"),
            "--json",
            str(out_json),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert res.returncode == 0, res.stderr
    data = json.loads(out_json.read_text())
    assert {"sentences", "with_cas", "coverage", "unknown_words", "gaps"} <= set(data)
    assert data["sentences"] >= 1900
    assert data["coverage"] >= 0.95
    assert "coverage:" in res.stdout


def test_coverage_missing_file_is_one_line_error(tmp_path):
    res = subprocess.run(
        [
            sys.executable,
            "-m",
            "marco_asp.cli",
            "coverage",
            str(tmp_path / "nope.xml"),
            "--json",
            str(tmp_path / "c.json"),
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert res.returncode != 0
    assert "Traceback" not in res.stderr and len(res.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "c.json").exists()
