"""Fuzzing: property-based tests over instruction text, maps and corpus entries.

The contract for any input: a result or one clear error line (a MarcoError, no other
exception, so no traceback), in bounded time, touching no file but the outputs.

CI runs a fixed, derandomised profile (seeded, a fixed number of examples per
property, about half a minute in all); ``MARCO_ASP_FUZZ=long`` runs many more
examples, and ``MARCO_ASP_FUZZ_EXAMPLES=N`` sets the count.  With
``MARCO_ASP_FUZZ_REPORT=FILE`` the suite writes, per property, the examples run and
the slowest example's time, and the peak memory seen (this process, solver children).

The map the texts are followed on:

    (0,0) --blue-- (1,0) --brick-- (2,0)      position 1 at (0,0); a lamp at (2,0)
                     |
                   grass
                     |
                   (1,1)  a chair
"""

from __future__ import annotations

import json
import os
import resource
import tempfile
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from marco_asp.errors import MarcoError

PROFILE = os.environ.get("MARCO_ASP_FUZZ", "ci")
_COUNTS = {
    "ci": {"text": 30, "map": 150, "corpus": 150, "cli": 25, "alias": 30, "entry": 120, "args": 40},
    "long": {
        "text": 600,
        "map": 3000,
        "corpus": 3000,
        "cli": 300,
        "alias": 600,
        "entry": 3000,
        "args": 800,
    },
}
#: a generous bound per example (the machine may be shared); the follower's own time
#: limit for a text is 2 s
BOUND_S = 20.0
MAX_ERROR_CHARS = 400

MAP_YAML = (
    "name: fuzz\nplaces:\n  - {at: [0, 0], position: 1}\n  - {at: [1, 0]}\n"
    "  - {at: [2, 0], object: lamp}\n  - {at: [1, 1], object: chair}\nsegments:\n"
    "  - {from: [0, 0], to: [1, 0], floor: blue}\n"
    "  - {from: [1, 0], to: [2, 0], floor: brick}\n"
    "  - {from: [1, 0], to: [1, 1], floor: grass}\n"
)

_STATS: dict[str, dict] = {}


def _examples(prop: str) -> int:
    return int(
        os.environ.get("MARCO_ASP_FUZZ_EXAMPLES") or _COUNTS.get(PROFILE, _COUNTS["ci"])[prop]
    )


def _settings(prop: str):
    return settings(
        max_examples=_examples(prop),
        derandomize=PROFILE == "ci",
        deadline=None,
        database=None,
        print_blob=True,
        suppress_health_check=[
            HealthCheck.too_slow,
            HealthCheck.filter_too_much,
            HealthCheck.data_too_large,
        ],
    )


class _Watch:
    """Times one example against the bound and keeps the property's figures."""

    def __init__(self, prop: str):
        self.prop = prop

    def __enter__(self):
        self.t0 = time.perf_counter()
        return self

    def __exit__(self, *exc):
        took = time.perf_counter() - self.t0
        s = _STATS.setdefault(self.prop, {"examples": 0, "worst_s": 0.0})
        s["examples"] += 1
        s["worst_s"] = round(max(s["worst_s"], took), 3)
        assert took < BOUND_S, f"{self.prop}: one example took {took:.1f} s"
        return False


def _one_line(exc: MarcoError) -> None:
    text = str(exc)
    assert "\n" not in text.strip(), text[:500]
    assert 0 < len(text) <= MAX_ERROR_CHARS, text[:500]
    assert "Traceback" not in text


def _tree(folder: Path) -> dict[str, tuple[int, int]]:
    return {
        str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
        for p in folder.rglob("*")
        if p.is_file()
    }


@pytest.fixture(scope="module", autouse=True)
def _report():
    yield
    path = os.environ.get("MARCO_ASP_FUZZ_REPORT")
    if path:
        peak = {
            "self_max_rss_mb": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 1),
            "children_max_rss_mb": round(
                resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024, 1
            ),
        }
        Path(path).write_text(
            json.dumps({"profile": PROFILE, "properties": _STATS, **peak}, indent=1) + "\n",
            encoding="utf-8",
        )


# -- instruction text ------------------------------------------------------------------

_WORDS = [
    "turn",
    "left",
    "right",
    "go",
    "forward",
    "walk",
    "down",
    "the",
    "blue",
    "brick",
    "grass",
    "hall",
    "to",
    "lamp",
    "chair",
    "and",
    "then",
    "until",
    "you",
    "see",
    "face",
    "around",
    "two",
    "3",
    "times",
    "this",
    "is",
    "position",
    "1",
    "past",
    "intersection",
    "end",
    "at",
    "so",
    "that",
    "of",
    "take",
    "a",
    "corner",
    "back",
    "blocks",
    "second",
    "after",
    "before",
    "not",
    "never",
    "with",
    "on",
    "your",
]
_NASTY = [
    ":-",
    "#script (python)",
    "#end.",
    "%",
    "%*",
    "*%",
    ".",
    ",",
    "(",
    ")",
    '"',
    "'",
    "\\",
    "\x00",
    "\x1b[31m",
    "\u202e",
    "é",
    "ß",
    "日本",
    "🙂",
    "\t",
    "\n",
    "\r",
    "not",
    "#show",
    "X",
    "_",
    "1e309",
    "-0",
    "99999999999999999999",
    "¬",
    "‐",
]

_texts = st.one_of(
    st.lists(st.sampled_from(_WORDS + _NASTY), max_size=60).map(" ".join),
    st.lists(st.sampled_from(_WORDS), min_size=1, max_size=12).map(
        lambda ws: (" ".join(ws) + ". ") * 3
    ),
    st.text(max_size=300),
)


@pytest.fixture(scope="module")
def follower_on_map(tmp_path_factory):
    from marco_asp.followers.asp import AspFollower
    from marco_asp.world.maps import parse_yaml_map

    folder = tmp_path_factory.mktemp("fuzzmap")
    m = parse_yaml_map(MAP_YAML, folder / "fuzz.yaml")
    follower = AspFollower(time_limit=2.0, cache=False)
    return follower, follower.planner(m)


@_settings("text")
@given(text=_texts, heading=st.sampled_from([0, 90, 180, 270]))
# found by the long profile: a number clingo has no integer for crashed the solver
@example(text="99999999999999999999", heading=0)
@example(text="walk 99999999999999999999 blocks", heading=90)
def test_fuzz_instruction_text_gives_a_walk_or_one_error_line(follower_on_map, text, heading):
    from marco_asp.followers.interface import Outcome
    from marco_asp.world.simulator import Pose

    follower, planner = follower_on_map
    with _Watch("text"):
        try:
            outcome = follower.follow_text(planner, text, Pose((0, 0), heading))
        except MarcoError as exc:
            _one_line(exc)
            return
    assert isinstance(outcome, Outcome)
    assert outcome.final.place in planner.map.places
    if outcome.error:
        assert "\n" not in outcome.error


# -- maps --------------------------------------------------------------------------------

_scalars = st.one_of(
    st.integers(-5, 5),
    st.integers(),
    st.floats(allow_nan=True),
    st.booleans(),
    st.none(),
    st.text(max_size=8),
    st.sampled_from(["blue", "grass", "lamp", "chair", "fish", "1,2", "[]"]),
)
_coords = st.one_of(
    st.lists(_scalars, max_size=3),
    st.tuples(st.integers(-3, 3), st.integers(-3, 3)).map(list),
    _scalars,
)


def _yaml_value(v) -> str:
    return json.dumps(v, allow_nan=True)  # JSON is YAML (NaN/Infinity become strings)


@st.composite
def _map_texts(draw) -> str:
    kind = draw(st.integers(0, 3))
    if kind == 0:  # structured, mostly plausible
        n = draw(st.integers(0, 8))
        lines = [f"name: {_yaml_value(draw(st.text(max_size=12)))}", "places:"]
        for _ in range(n):
            entry = {"at": draw(_coords)}
            if draw(st.booleans()):
                entry["object"] = draw(_scalars)
            if draw(st.booleans()):
                entry["position"] = draw(_scalars)
            lines.append("  - " + _yaml_value(entry))
        lines.append("segments:")
        for _ in range(draw(st.integers(0, 8))):
            entry = {"from": draw(_coords), "to": draw(_coords), "floor": draw(_scalars)}
            if draw(st.booleans()):
                entry["picture"] = draw(_scalars)
            lines.append("  - " + _yaml_value(entry))
        return "\n".join(lines) + "\n"
    if kind == 1:  # the good map with a few characters changed
        text = MAP_YAML
        for _ in range(draw(st.integers(1, 4))):
            i = draw(st.integers(0, len(text) - 1))
            text = text[:i] + draw(st.sampled_from(list("[]{}:,-&*!%#'\"\n 09x."))) + text[i + 1 :]
        return text
    if kind == 2:  # YAML features: anchors, aliases, tags, deep nesting
        depth = draw(st.integers(1, 200))
        return draw(
            st.sampled_from(
                [
                    "a: &x [1, 2]\nb: *x\n",
                    "name: !!python/object:os.system x\n",
                    "name: " + "[" * depth + "]" * depth + "\n",
                    "--- \n...\n",
                    "name: x\n---\nname: y\n",
                    "places: !!binary aGVsbG8=\n",
                    "? [a]\n: b\n",
                ]
            )
        )
    return draw(st.text(max_size=200))


@_settings("map")
@given(text=_map_texts(), suffix=st.sampled_from([".yaml", ".xml"]))
def test_fuzz_map_files_load_or_fail_in_one_line(text, suffix):
    from marco_asp.replay.render import render_svg
    from marco_asp.world.maps import load_map
    from marco_asp.world.simulator import Pose, view

    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / f"m{suffix}"
        if suffix == ".xml":  # the same content wrapped as a SAIL map, mostly malformed
            text = f"<map name='f'>{text}</map>" if "<" not in text else text
        path.write_text(text, encoding="utf-8", errors="surrogatepass")
        with _Watch("map"):
            try:
                m = load_map(path)
            except MarcoError as exc:
                _one_line(exc)
                return
            assert m.places
            svg = render_svg(m)
            assert svg.rstrip().endswith("</svg>")
            place = next(iter(m.places))
            for h in (0, 90, 180, 270):
                view(m, Pose(place, h))


# -- corpus entries ------------------------------------------------------------------

_attr = st.one_of(
    st.sampled_from(
        ["fuzz", "FUZZ", "../fuzz", "/etc/passwd", "", "fuzz ", "a/b", "nowhere", "fu\x00zz"]
    ),
    st.text(max_size=10),
)
_path_text = st.one_of(
    st.lists(
        st.tuples(
            st.integers(-2, 3), st.integers(-2, 3), st.sampled_from([0, 90, 180, 270, -1, 45, 360])
        ),
        max_size=6,
    ).map(lambda ps: "[" + ", ".join(f"({x}, {y}, {h})" for x, y, h in ps) + "]"),
    st.text(max_size=30),
    st.just("[(0, 0, 90), (1, 0, 90)]"),
    st.just("[(0, 0, 99999999999999999999999)]"),
)


def _xml_escape(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")


@st.composite
def _corpus_texts(draw) -> tuple[str, str]:
    kind = draw(st.sampled_from(["SingleSentence", "Paragraph"]))
    entries = []
    for i in range(draw(st.integers(0, 3))):
        attrs = {"id": draw(st.one_of(st.just(f"{i}-1"), st.text(max_size=5))), "map": draw(_attr)}
        if kind == "Paragraph":
            attrs["start"] = draw(st.one_of(st.just("(0, 0)"), st.text(max_size=8)))
            attrs["end"] = draw(
                st.one_of(st.just("(2, 0)"), st.just("(9, 9)"), st.text(max_size=8))
            )
        text = draw(st.one_of(st.just("turn left"), st.text(max_size=40)))
        a = " ".join(f'{k}="{_xml_escape(v)}"' for k, v in attrs.items())
        entries.append(
            f"<example {a}><instruction>{_xml_escape(text)}</instruction>"
            f"<path>{_xml_escape(draw(_path_text))}</path></example>"
        )
    body = "<examples>" + "".join(entries) + "</examples>"
    if draw(st.booleans()):
        i = draw(st.integers(0, len(body)))
        body = (
            body[:i]
            + draw(st.sampled_from(["<", ">", "&", '"', "<!DOCTYPE x [<!ENTITY a 'b'>]>", ""]))
            + body[i:]
        )
    return kind, body


@_settings("corpus")
@given(corpus=_corpus_texts())
def test_fuzz_corpus_entries_load_or_fail_in_one_line(corpus):
    from marco_asp.experiments.protocol import load_instructions

    kind, body = corpus
    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        (folder / "fuzz.yaml").write_text(MAP_YAML, encoding="utf-8")
        path = folder / f"{kind}.fuzz.xml"
        path.write_text(body, encoding="utf-8", errors="surrogatepass")
        with _Watch("corpus"):
            try:
                instructions, maps = load_instructions([path], folder, None)
            except MarcoError as exc:
                _one_line(exc)
                return
        for ins in instructions:
            m = maps[ins.map]
            assert ins.start in m.places and ins.end in m.places
            assert all(p[:2] in m.places for p in ins.path)


# -- commands: nothing touched but the output ----------------------------------------


@_settings("cli")
@given(
    map_text=_map_texts(),
    trace=st.text(max_size=40),
    out_name=st.sampled_from(["out.svg", "sub/out.svg", "m.yaml", "-"]),
)
# found by the long profile: a line break in the trace made the error two lines
@example(map_text="", trace="0\n0", out_name="out.svg")
@example(map_text="", trace="-:", out_name="out.svg")
def test_fuzz_render_touches_nothing_but_its_output(map_text, trace, out_name):
    import contextlib
    import io

    from marco_asp.cli import main

    with tempfile.TemporaryDirectory() as d:
        folder = Path(d)
        (folder / "m.yaml").write_text(map_text, encoding="utf-8", errors="surrogatepass")
        before = _tree(folder)
        out = str(folder / out_name) if out_name != "-" else "-"
        stdout, stderr = io.StringIO(), io.StringIO()
        with _Watch("cli"), contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            # --trace=VALUE: a value that starts with '-' is a trace, not an option
            rc = main(["render", "--map", str(folder / "m.yaml"), f"--trace={trace}", "-o", out])
        err = stderr.getvalue()
        assert "Traceback" not in err
        after = _tree(folder)
        if rc == 0:
            changed = {k for k in set(before) | set(after) if before.get(k) != after.get(k)}
            assert changed <= ({out_name} if out_name != "-" else set()), changed
        else:
            assert rc == 2 and err.count("\n") == 1 and err.startswith("marco-asp: error: "), err
            assert after == before  # a failed command writes nothing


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

_VALUES = ["", "-", "0", "-1", "1", "90", "1e309", "nan", "x" * 300, "1,0", "..", "/dev/null"]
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
        with _Watch("args"), contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            try:
                rc = main(argv)
            except SystemExit as exc:  # argparse: usage and one error line
                rc = exc.code
        err = stderr.getvalue()
        assert "Traceback" not in err, err
        assert rc in (0, 1, 2, 3), (argv, rc, err)
        if rc == 2:
            errors = [ln for ln in err.splitlines() if "error: " in ln]
            assert len(errors) == 1, (argv, err)
        assert {p: p.read_bytes() for p in read} == before, argv  # no input changed
