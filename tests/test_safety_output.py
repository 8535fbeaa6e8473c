"""Outputs never replace what they should write through, never overwrite an input, are
checked before the work, and survive a closed stdout."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from marco_asp.cli import main
from marco_asp.errors import MarcoError
from marco_asp.io.atomic import write_text

REPO = Path(__file__).resolve().parents[1]
DEMO = REPO / "maps" / "demo.yaml"
# a two-place SAIL map:  (0,0) --blue-- (1,0)
TINY_XML = (
    '<map name="tiny"><node x="0" y="0" id="1"/><node x="1" y="0" item="lamp"/>'
    '<edge node1="0,0" node2="1,0" floor="blue"/></map>\n'
)


def _env() -> dict:
    import marco_asp  # the code under test, wherever it is imported from

    code = str(Path(marco_asp.__file__).resolve().parents[1])
    return {**os.environ, "PYTHONPATH": code, "MARCO_ASP_CACHE": "off"}


def _one_error_line(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("marco-asp: error: "), err
    return err


def test_a_symlinked_output_stays_a_link_and_its_target_is_replaced(tmp_path):
    target = tmp_path / "real.svg"
    target.write_text("old", encoding="utf-8")
    link = tmp_path / "link.svg"
    link.symlink_to(target)
    assert main(["render", "--map", str(DEMO), "-o", str(link)]) == 0
    assert link.is_symlink()
    assert "<svg" in target.read_text(encoding="utf-8")
    # no temporary file left beside either
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.svg", "real.svg"]


def test_a_fifo_is_written_through_not_replaced(tmp_path):
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    got: list[bytes] = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_bytes()), daemon=True)
    reader.start()
    write_text(fifo, "through the pipe\n")
    reader.join(5)
    assert got == [b"through the pipe\n"]
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


def test_a_character_device_is_written_through(tmp_path):
    # /dev/null stays a device (the old writer renamed a plain file over it as root);
    # a symlink to it is followed too
    link = tmp_path / "null"
    link.symlink_to(os.devnull)
    write_text(link, "discarded\n")
    write_text(os.devnull, "discarded\n")
    assert stat.S_ISCHR(os.stat(os.devnull).st_mode)
    assert link.is_symlink()


def test_an_output_named_dash_goes_to_stdout(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "marco_asp.cli", "render", "--map", str(DEMO), "-o", "-"],
        capture_output=True,
        text=True,
        env=_env(),
        cwd=tmp_path,
        timeout=60,
    )
    assert out.returncode == 0, out.stderr
    assert "<svg" in out.stdout and out.stdout.rstrip().endswith("</svg>")
    assert "-: map Demo" in out.stderr  # the summary moves out of the way
    assert list(tmp_path.iterdir()) == []  # no file named "-"


def test_an_existing_output_file_keeps_its_mode(tmp_path):
    out = tmp_path / "m.svg"
    out.write_text("old", encoding="utf-8")
    out.chmod(0o640)
    write_text(out, "new")
    assert stat.S_IMODE(out.stat().st_mode) == 0o640 and out.read_text() == "new"


def test_import_map_refuses_to_overwrite_its_input(tmp_path, capsys):
    src = tmp_path / "map-tiny.xml"
    src.write_text(TINY_XML, encoding="utf-8")
    assert main(["import-map", str(src), "-o", str(src)]) == 2
    assert "is also an input" in _one_error_line(capsys)
    assert src.read_text(encoding="utf-8") == TINY_XML
    # also through a symlink to it
    link = tmp_path / "alias.xml"
    link.symlink_to(src)
    assert main(["import-map", str(src), "-o", str(link)]) == 2
    _one_error_line(capsys)
    assert src.read_text(encoding="utf-8") == TINY_XML


def test_a_map_without_places_leaves_the_old_output_alone(tmp_path, capsys):
    src = tmp_path / "empty.xml"
    src.write_text('<map name="empty"></map>\n', encoding="utf-8")
    out = tmp_path / "out.yaml"
    out.write_text("precious\n", encoding="utf-8")
    assert main(["import-map", str(src), "-o", str(out)]) == 2
    assert "without places" in _one_error_line(capsys)
    assert out.read_text(encoding="utf-8") == "precious\n"


@pytest.mark.parametrize(
    "argv_of",
    [
        lambda d: ["coverage", str(d / "c.xml"), "--json", str(d / "no" / "c.json")],
        lambda d: [
            "evaluate",
            str(d / "c.xml"),
            "--maps",
            str(d),
            "--json",
            str(d / "no" / "e.json"),
        ],
        lambda d: ["render", "--map", str(DEMO), "-o", str(d / "no" / "r.svg")],
        lambda d: [
            "follow",
            "--map",
            str(DEMO),
            "--start",
            "1",
            "turn left",
            "--render",
            str(d / "no" / "f.svg"),
        ],
    ],
)
def test_output_folders_are_checked_before_the_work(tmp_path, capsys, argv_of):
    # the corpus file is bad on purpose: the output check must come first
    (tmp_path / "c.xml").write_text("<examples>", encoding="utf-8")
    assert main(argv_of(tmp_path)) == 2
    assert "does not exist" in _one_error_line(capsys)


def test_an_output_that_is_an_input_of_evaluate_is_refused(tmp_path, capsys):
    corpus = tmp_path / "c.xml"
    corpus.write_text("<examples/>", encoding="utf-8")
    assert main(["evaluate", str(corpus), "--maps", str(tmp_path), "--json", str(corpus)]) == 2
    assert "is also an input" in _one_error_line(capsys)
    assert corpus.read_text(encoding="utf-8") == "<examples/>"


def test_an_unwritable_folder_is_refused_before_the_work(tmp_path):
    if os.geteuid() == 0:
        # root writes anywhere: a read-only folder is no obstacle to check for
        pytest.skip("running as root")
    from marco_asp.io.atomic import check_output

    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        with pytest.raises(MarcoError, match="not writable"):
            check_output(ro / "x.json", "--json")
    finally:
        ro.chmod(0o700)


SAIL_CORPUS = (
    '<examples><example id="1-1" map="tiny"><instruction>turn left</instruction>'
    "<path>[(0, 0, 90), (0, 0, 0)]</path></example></examples>\n"
)


def test_a_closed_stdout_keeps_the_json_and_says_so(tmp_path):
    (tmp_path / "map-tiny.xml").write_text(TINY_XML, encoding="utf-8")
    corpus = tmp_path / "SingleSentence.tiny.xml"
    corpus.write_text(SAIL_CORPUS, encoding="utf-8")
    cmd = (
        f"{sys.executable} -m marco_asp.cli evaluate {corpus} --maps {tmp_path}"
        f" --follower stay --jobs 1 --json {tmp_path / 'r.json'} | (exit 0)"
    )
    out = subprocess.run(
        ["bash", "-c", "set -o pipefail; " + cmd],
        capture_output=True,
        text=True,
        env=_env(),
        timeout=60,
    )
    assert "Traceback" not in out.stderr and "BrokenPipe" not in out.stderr, out.stderr
    assert (tmp_path / "r.json").is_file()  # the file output is not lost
    assert out.returncode == 141, (out.returncode, out.stderr)
    assert "standard output was closed" in out.stderr


def test_in_process_a_broken_stdout_is_exit_141_not_a_traceback(tmp_path, capsys, monkeypatch):
    class Closed:
        def write(self, s):
            raise BrokenPipeError

        def flush(self):
            raise BrokenPipeError

    (tmp_path / "map-tiny.xml").write_text(TINY_XML, encoding="utf-8")
    corpus = tmp_path / "SingleSentence.tiny.xml"
    corpus.write_text(SAIL_CORPUS, encoding="utf-8")
    monkeypatch.setattr(
        "marco_asp.io.atomic._stdout_closed",
        lambda: __import__("marco_asp.io.atomic").io.atomic._LOST.__setitem__(0, True),
    )
    monkeypatch.setattr(sys, "stdout", Closed())
    rc = main(
        [
            "evaluate",
            str(corpus),
            "--maps",
            str(tmp_path),
            "--follower",
            "stay",
            "--jobs",
            "1",
            "--json",
            str(tmp_path / "r.json"),
        ]
    )
    assert rc == 141
    assert (tmp_path / "r.json").is_file()
