"""The faster allocator for batch commands (marco_asp/cli/allocator.py): when a command
re-executes itself with jemalloc preloaded, and when it leaves the process alone."""

import subprocess
import sys

import pytest

from marco_asp.cli import allocator
from marco_asp.cli import app as cli


@pytest.fixture
def fake_library(tmp_path, monkeypatch):
    lib = tmp_path / "libjemalloc.so.2"
    lib.write_bytes(b"")
    monkeypatch.setattr(allocator, "CANDIDATES", (str(tmp_path / "missing.so"), str(lib)))
    monkeypatch.delenv(allocator.SWITCH, raising=False)
    monkeypatch.delenv("LD_PRELOAD", raising=False)
    return str(lib)


def test_reexec_runs_the_same_command_line_with_the_library_preloaded(fake_library, monkeypatch):
    monkeypatch.setenv("LD_PRELOAD", "/opt/other.so")
    executable, argv, env = allocator.reexec_command()
    assert executable == sys.executable
    assert argv == list(sys.orig_argv)
    assert env["LD_PRELOAD"] == fake_library + ":/opt/other.so"


def test_no_reexec_when_switched_off_already_preloaded_or_missing(fake_library, monkeypatch):
    monkeypatch.setenv(allocator.SWITCH, "system")
    assert allocator.reexec_command() is None
    monkeypatch.delenv(allocator.SWITCH)
    monkeypatch.setenv("LD_PRELOAD", fake_library)
    assert allocator.reexec_command() is None
    monkeypatch.delenv("LD_PRELOAD")
    monkeypatch.setattr(allocator, "CANDIDATES", ("/nonexistent/libjemalloc.so.2",))
    assert allocator.reexec_command() is None


def test_main_with_arguments_never_reexecutes(fake_library, monkeypatch, tmp_path):
    # a library caller or a test passes argv: its process must not be replaced
    def refuse(*args):
        raise AssertionError("re-executed")

    monkeypatch.setattr(allocator.os, "execve", refuse)
    assert cli.main(["evaluate", str(tmp_path / "missing.xml"), "--maps", str(tmp_path)]) == 2


@pytest.mark.skipif(allocator.library() is None, reason="jemalloc is not installed")
def test_the_reexecuted_process_runs_on_jemalloc():
    code = (
        "from marco_asp.cli.allocator import use_fast_allocator; use_fast_allocator(); "
        "print('jemalloc' in open('/proc/self/maps').read())"
    )
    env = {
        k: v
        for k, v in __import__("os").environ.items()
        if k not in ("LD_PRELOAD", allocator.SWITCH)
    }
    out = subprocess.run(
        [sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True
    ).stdout
    assert out.strip() == "True"
