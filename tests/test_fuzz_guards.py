"""Fuzzing the guards of issue 23: outputs that are inputs, corrupted cache entries, and
each command's arguments.  Profiles, counts and the report: tests/fuzzing.py.

The files the commands read (tests/fuzzing.py draws the map fuzz.yaml):

    map-tiny.xml:  (0,0) --blue-- (1,0)    a SAIL map, a lamp at (1,0)
    SingleSentence.fuzz.xml: "turn left" on fuzz.yaml from (0,0) facing 90
    a.json, b.json: reports; trace.txt: a route
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzzing import (  # noqa: F401 - fuzz_report: the report fixture, used by pytest
    MAP_YAML,
    _settings,
    _Watch,
    fuzz_report,
)

# -- outputs that are inputs ---------------------------------------------------------

TINY_XML = (
    '<map name="tiny"><node x="0" y="0" id="1"/><node x="1" y="0" item="lamp"/>'
    '<edge node1="0,0" node2="1,0" floor="blue"/></map>\n'
)
CORPUS_XML = (
    '<examples><example id="1-1" map="fuzz"><instruction>turn left</instruction>'
    "<path>[(0, 0, 90), (0, 0, 0)]</path></example></examples>\n"
)


def _inputs_folder(folder: Path) -> None:
    """fuzz.yaml (a map), map-tiny.xml (a SAIL map), SingleSentence.fuzz.xml (a corpus),
    a.json and b.json (reports), trace.txt (a route) and sub/ (a folder)."""
    (folder / "fuzz.yaml").write_text(MAP_YAML, encoding="utf-8")
    (folder / "map-tiny.xml").write_text(TINY_XML, encoding="utf-8")
    (folder / "SingleSentence.fuzz.xml").write_text(CORPUS_XML, encoding="utf-8")
    for name in ("a.json", "b.json"):
        (folder / name).write_text('{"items": []}\n', encoding="utf-8")
    (folder / "trace.txt").write_text("0,0,90;1,0,90\n", encoding="utf-8")
    (folder / "sub").mkdir()


#: command -> (argv with {NAME} for the input files, the inputs, its file outputs)
_COMMAND_PATHS = {
    "coverage": (
        ["coverage", "{SingleSentence.fuzz.xml}"],
        ["SingleSentence.fuzz.xml"],
        ["--json"],
    ),
    "view": (
        ["view", "--map", "{fuzz.yaml}", "--at", "1", "--heading", "0"],
        ["fuzz.yaml"],
        ["--json"],
    ),
    "render": (
        ["render", "--map", "{fuzz.yaml}", "--trace-file", "{trace.txt}"],
        ["fuzz.yaml", "trace.txt"],
        ["-o"],
    ),
    "import-map": (["import-map", "{map-tiny.xml}"], ["map-tiny.xml"], ["-o"]),
    "compare": (
        ["compare", "{a.json}", "{b.json}"],
        ["a.json", "b.json"],
        ["--json", "--markdown"],
    ),
    "follow": (
        ["follow", "--map", "{fuzz.yaml}", "--start", "1", "turn left"],
        ["fuzz.yaml"],
        ["--json", "--render"],
    ),
    "evaluate": (
        ["evaluate", "{SingleSentence.fuzz.xml}", "--maps", "{.}"],
        ["SingleSentence.fuzz.xml", "fuzz.yaml", "map-tiny.xml"],
        ["--json", "--markdown"],
    ),
    "train-crf": (
        ["train-crf", "{SingleSentence.fuzz.xml}", "--maps", "{.}"],
        ["SingleSentence.fuzz.xml", "fuzz.yaml", "map-tiny.xml"],
        ["-o"],
    ),
}


def _fill(arg: str, names: dict[str, str]) -> str:
    """``{NAME}`` -> the path of the input file NAME; any other argument as it is."""
    return names[arg[1:-1]] if arg.startswith("{") and arg.endswith("}") else arg


#: ways to name an existing file other than its plain path
_ALIASES = ["plain", "dot", "parent", "double-slash", "symlink", "hard link", "link to link"]


def _alias(folder: Path, name: str, how: str) -> str:
    target = folder / name
    if how == "plain":
        return str(target)
    if how == "dot":
        return f"{folder}/./{name}"
    if how == "parent":
        return f"{folder}/sub/../{name}"
    if how == "double-slash":
        return f"{folder}//{name}"
    link = folder / f"alias-{how.replace(' ', '-')}-{name}"
    if how == "symlink":
        link.symlink_to(target)
    elif how == "hard link":
        os.link(target, link)
    else:
        middle = folder / f"middle-{name}"
        middle.symlink_to(target)
        link.symlink_to(middle)
    return str(link)


@_settings("alias")
@given(
    command=st.sampled_from(sorted(_COMMAND_PATHS)),
    pick=st.integers(0, 100),
    how=st.sampled_from(_ALIASES),
    option=st.integers(0, 1),
    other=st.sampled_from(["", "-", "out.txt"]),
)
def test_fuzz_any_output_that_is_an_input_is_refused(command, pick, how, option, other):
    """Whatever input, however it is named, whichever output option: exit 2, one line,
    not a byte changed."""
    import contextlib
    import io

    from marco_asp.cli import main

    argv_t, inputs, outputs = _COMMAND_PATHS[command]
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        _inputs_folder(folder)
        victim = inputs[pick % len(inputs)]
        target = _alias(folder, victim, how)
        before = {p: p.read_bytes() for p in folder.rglob("*") if p.is_file()}
        names = {n: str(folder / n) for n in inputs} | {".": str(folder)}
        argv = [_fill(a, names) for a in argv_t]
        chosen = outputs[option % len(outputs)]
        argv += [chosen, target]
        if other and len(outputs) > 1:  # the other output elsewhere, or on stdout
            rest = next(o for o in outputs if o != chosen)
            argv += [rest, other if other == "-" else str(folder / other)]
        stdout, stderr = io.StringIO(), io.StringIO()
        with (
            _Watch("alias"),
            contextlib.redirect_stdout(stdout),
            contextlib.redirect_stderr(stderr),
        ):
            rc = main(argv)
        err = stderr.getvalue()
        assert rc == 2, (argv, err)
        lines = [ln for ln in err.splitlines() if ln.startswith("marco-asp: error: ")]
        assert len(lines) == 1 and "is also an input" in lines[0], err
        assert {p: p.read_bytes() for p in folder.rglob("*") if p.is_file()} == before


# -- cache entries -----------------------------------------------------------------------


@pytest.fixture(scope="module")
def stored_run(tmp_path_factory):
    """(key, the sealed entry's bytes, the Outcome) of one real run on the fuzz map."""
    from marco_asp.followers.asp import AspFollower, outcome_to_dict
    from marco_asp.followers.cache import ResultCache
    from marco_asp.world.maps import parse_yaml_map
    from marco_asp.world.simulator import Pose

    folder = tmp_path_factory.mktemp("fuzzcache")
    m = parse_yaml_map(MAP_YAML, folder / "fuzz.yaml")
    follower = AspFollower(time_limit=5.0, cache=False)
    outcome = follower.follow_text(follower.planner(m), "turn left", Pose((0, 0), 90))
    cache = ResultCache(folder / "cache")
    key = "c" * 64
    cache.put(key, outcome_to_dict(outcome))
    entry = folder / "cache" / "cc" / f"{key}.json"
    return key, entry.read_bytes(), outcome_to_dict(outcome)


_json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(max_size=8),
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6), inner, max_size=4)
    ),
    max_leaves=20,
)


@st.composite
def _corruptions(draw, data: bytes) -> bytes:
    kind = draw(st.sampled_from(["flip", "truncate", "insert", "json", "deep", "swap"]))
    if kind == "flip":
        i = draw(st.integers(0, len(data) - 1))
        return data[:i] + bytes([data[i] ^ draw(st.integers(1, 255))]) + data[i + 1 :]
    if kind == "truncate":
        return data[: draw(st.integers(0, len(data) - 1))]
    if kind == "insert":
        i = draw(st.integers(0, len(data)))
        return data[:i] + draw(st.binary(min_size=1, max_size=20)) + data[i:]
    if kind == "json":
        return json.dumps(draw(_json_values)).encode()
    if kind == "deep":
        n = draw(st.integers(10, 200_000))
        return b"[" * n + b"]" * n
    # two bytes of the digest or key exchanged
    i, j = draw(st.integers(0, len(data) - 1)), draw(st.integers(0, len(data) - 1))
    b = bytearray(data)
    b[i], b[j] = b[j], b[i]
    return bytes(b)


@_settings("entry")
@given(data=st.data())
def test_fuzz_a_corrupted_cache_entry_is_a_hit_with_the_right_value_or_a_miss(stored_run, data):
    from marco_asp.followers.asp import outcome_from_dict, outcome_to_dict
    from marco_asp.followers.cache import ResultCache

    key, sealed, value = stored_run
    bad = data.draw(_corruptions(sealed))
    with tempfile.TemporaryDirectory() as d:
        cache = ResultCache(Path(d))
        (Path(d) / key[:2]).mkdir(mode=0o700)
        (Path(d) / key[:2] / f"{key}.json").write_bytes(bad)
        with _Watch("entry"):
            hit = cache.get(key, outcome_from_dict)
        assert hit is None or outcome_to_dict(hit) == value


@_settings("entry")
@given(data=st.data())
def test_fuzz_a_resealed_entry_with_wrong_parts_is_a_miss_or_a_well_typed_hit(stored_run, data):
    """A writer who knows the seal (this user): any part replaced by any JSON value is
    a miss, or an Outcome every field of which has its type (no crash later)."""
    from marco_asp.followers.asp import outcome_from_dict
    from marco_asp.followers.cache import ResultCache, seal
    from marco_asp.world.simulator import Pose

    key, _, value = stored_run
    changed = json.loads(json.dumps(value))
    node, path = changed, []
    while isinstance(node, (dict, list)) and node and data.draw(st.booleans()):
        k = data.draw(st.sampled_from(sorted(node) if isinstance(node, dict) else range(len(node))))
        path.append(k)
        if not isinstance(node[k], (dict, list)):
            break
        node = node[k]
    if path:
        parent = changed
        for k in path[:-1]:
            parent = parent[k]
        parent[path[-1]] = data.draw(_json_values)
    with tempfile.TemporaryDirectory() as d:
        cache = ResultCache(Path(d))
        (Path(d) / key[:2]).mkdir(mode=0o700)
        (Path(d) / key[:2] / f"{key}.json").write_text(json.dumps(seal(key, changed)))
        with _Watch("entry"):
            hit = cache.get(key, outcome_from_dict)
        if hit is not None:
            assert isinstance(hit.final, Pose) and isinstance(hit.declared, bool)
            assert all(isinstance(a["from"], list) for a in hit.actions)
            assert all(
                isinstance(hit.details.get(f"{k}_ms", 0.0), (int, float))
                for k in ("parse", "ground", "solve", "replay")
            )


# -- each command's arguments ------------------------------------------------------------

#: (run in the temporary folder: a relative value names a file there, "sub/.." the folder)
_VALUES = ["", "-", "0", "-1", "1", "90", "1e309", "nan", "x" * 300, "1,0", "sub/..", "/dev/null"]
#: command -> its options with a value (what to fuzz), and the arguments that make a run
_COMMAND_OPTIONS = {
    "follow": (
        ["--start", "--heading", "--time-limit", "--json", "--mode", "--variant"],
        ["--map", "{fuzz.yaml}", "turn left"],
    ),
    "parse": (["--json"], ["go to the lamp"]),
    "view": (["--at", "--heading", "--json"], ["--map", "{fuzz.yaml}"]),
    "render": (["--trace", "--target", "--title", "-o"], ["--map", "{fuzz.yaml}"]),
    "coverage": (["--top", "--json"], ["{SingleSentence.fuzz.xml}"]),
    "compare": (["--shown", "--json", "--markdown", "--maps"], ["{a.json}", "{b.json}"]),
    "report": (["--max-pictures", "-o", "--maps"], ["{a.json}"]),
    "evaluate": (
        ["--limit", "--jobs", "--time-limit", "--json", "--follower", "--cluster"],
        ["{SingleSentence.fuzz.xml}", "--maps", "{.}"],
    ),
    "import-map": (["-o"], ["{map-tiny.xml}"]),
}


@_settings("args")
@given(
    command=st.sampled_from(sorted(_COMMAND_OPTIONS)),
    data=st.data(),
)
def test_fuzz_each_commands_arguments_give_a_result_or_one_error_line(command, data):
    """Any values of a command's options: exit 0 or 1 with a result, or 2 with one error
    line (argparse's usage counts as one), never a traceback, no input changed."""
    import contextlib
    import io

    from marco_asp.cli import main

    options, fixed = _COMMAND_OPTIONS[command]
    chosen = data.draw(st.lists(st.sampled_from(options), max_size=3, unique=True))
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        _inputs_folder(folder)
        names = {p.name: str(p) for p in folder.iterdir()} | {".": str(folder)}
        argv = [command] + [_fill(a, names) for a in fixed]
        for opt in chosen:
            value = data.draw(st.sampled_from(_VALUES + [str(folder / "out.x"), names["a.json"]]))
            if opt == "--time-limit" and value not in ("0", "-1", "nan", "1e309", ""):
                value = "1"  # a bounded run
            argv.append(f"{opt}={value}")
        if command == "evaluate":
            argv += ["--limit=1", "--jobs=1"] if "--limit" not in chosen else ["--jobs=1"]
        # the command's inputs: the files its fixed arguments name (a folder: its maps)
        named = [n for a in fixed for n in names if a == "{" + n + "}"]
        read = [folder / n for n in named if n != "."]
        if "." in named:
            read += [folder / "fuzz.yaml", folder / "map-tiny.xml"]
        before = {p: p.read_bytes() for p in read}
        stdout, stderr = io.StringIO(), io.StringIO()
        cwd = os.getcwd()
        os.chdir(folder)  # what a relative value writes stays in the temporary folder
        try:
            with (
                _Watch("args"),
                contextlib.redirect_stdout(stdout),
                contextlib.redirect_stderr(stderr),
            ):
                try:
                    rc = main(argv)
                except SystemExit as exc:  # argparse: usage and one error line
                    rc = exc.code
        finally:
            os.chdir(cwd)
        err = stderr.getvalue()
        assert "Traceback" not in err, err
        assert rc in (0, 1, 2, 3), (argv, rc, err)
        if rc == 2:
            errors = [ln for ln in err.splitlines() if "error: " in ln]
            assert len(errors) == 1, (argv, err)
        assert {p: p.read_bytes() for p in read} == before, argv  # no input changed
