"""The conventions of a command-line program: --version, ``python -m marco_asp``, the
shipped data found from any folder, maps by name, documented exit codes."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

import marco_asp
from marco_asp.cli import main
from marco_asp.errors import MapError
from marco_asp.maps import load_map, shipped_map

REPO_ROOT = Path(__file__).resolve().parents[1]


def test_version_from_python_dash_m(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(REPO_ROOT))
    done = subprocess.run([sys.executable, "-m", "marco_asp", "--version"], cwd=tmp_path,
                          env=env, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"marco-asp {marco_asp.__version__}"


def test_shipped_data_folders_exist():
    # in a checkout these are the top-level folders; in a wheel, marco_asp/_data/NAME
    assert (marco_asp.ASP_DIR / "variants.yaml").is_file()
    assert (marco_asp.LEXICON_DIR / "objects.yaml").is_file()
    assert (marco_asp.MAPS_DIR / "demo.yaml").is_file()


def test_a_shipped_map_is_reachable_by_name_from_any_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert shipped_map("demo") == marco_asp.MAPS_DIR / "demo.yaml"
    assert load_map("demo").places
    # a file of that name in the working folder wins over the shipped map
    (tmp_path / "demo").write_text("x")
    assert shipped_map("demo") is None


def test_an_unknown_map_name_lists_the_shipped_maps(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(MapError, match=r"dmo: no such map file.*shipped: .*demo"):
        load_map("dmo")


def test_help_documents_the_exit_codes(capsys):
    with pytest.raises(SystemExit):
        main(["follow", "--help"])
    out = capsys.readouterr().out
    assert "exit status:" in out and "  2  bad input" in out
