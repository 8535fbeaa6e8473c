"""`.ci/run` meets the project as a new user does: it makes a fresh virtual environment,
sets it up with `scripts/setup.sh` *inside* it (so the newest dependencies are what the
tests meet, not this machine's), and runs there the README's two commands.  Read from
the files themselves: the script cannot run inside the suite it runs."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
SETUP = "bash scripts/setup.sh && "


def readme_commands() -> list[str]:
    """The commands of the README's first code block, after its set-up prefix (shell
    quotes taken off, as from .ci/run's lines)."""
    text = (REPO_ROOT / "README.md").read_text(encoding="utf-8")
    block = re.search(r"```\n(.*?)```", text, re.S).group(1)
    lines = [ln for ln in block.splitlines() if ln.strip()]
    assert lines and all(ln.startswith(SETUP) for ln in lines), lines
    return [ln[len(SETUP) :].replace('"', "") for ln in lines]


def ci_lines() -> list[str]:
    """The script's command lines, comments left out and shell quotes taken off."""
    text = (REPO_ROOT / ".ci" / "run").read_text(encoding="utf-8")
    return [
        ln.strip().replace('"', "")
        for ln in text.splitlines()
        if ln.strip() and not ln.lstrip().startswith("#")
    ]


def first(lines: list[str], pattern: str) -> int:
    found = [i for i, ln in enumerate(lines) if re.search(pattern, ln)]
    assert found, f".ci/run has no line matching {pattern!r}"
    return found[0]


def test_ci_sets_up_a_fresh_venv_and_runs_the_readme_commands_in_it():
    lines = ci_lines()
    made = first(lines, r"^python3 -m venv (\S+)")
    venv = re.search(r"^python3 -m venv (\S+)", lines[made]).group(1)
    activated = first(lines, rf"^(source|\.) {re.escape(venv)}/bin/activate$")
    setup = first(lines, r"^bash scripts/setup\.sh$")
    unset = first(lines, r"^unset PYTHONPATH\b")
    # the venv is active before setup installs into it, and nothing points Python at
    # another copy of the code
    assert unset < setup and made < activated < setup
    left = first(lines, r"^deactivate$")
    for command in readme_commands():
        at = next((i for i, ln in enumerate(lines) if ln.startswith(command)), None)
        assert at is not None, f".ci/run does not run the README's {command!r}"
        assert setup < at < left, f"{command!r} is not run inside the fresh venv"


def test_setup_installs_the_checkout_with_the_test_extra_into_the_active_python():
    # `python3 -m pip`, not a fixed interpreter: inside .ci/run's venv that is the venv's
    text = (REPO_ROOT / "scripts" / "setup.sh").read_text(encoding="utf-8")
    assert re.search(r"^python3 -m pip install .*-e '\.\[test\]'", text, re.M)


def test_a_test_that_needs_the_corpus_skips_with_a_reason_where_it_is_absent(tmp_path, monkeypatch):
    """A clone without ../shared/corpus passes with skips (it failed with "corpus not
    found"); the reason says where the corpus was looked for."""
    import conftest

    monkeypatch.setattr(conftest, "CORPUS_DIR", tmp_path / "shared" / "corpus")
    with pytest.raises(pytest.skip.Exception) as skipped:
        conftest.need_corpus()
    assert f"needs the SAIL corpus at {tmp_path}" in str(skipped.value)
