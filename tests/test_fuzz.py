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
import tempfile
from pathlib import Path

import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from fuzzing import (  # noqa: F401 - fuzz_report: the report fixture, used by pytest
    MAP_YAML,
    _one_line,
    _settings,
    _tree,
    _Watch,
    fuzz_report,
)
from marco_asp.errors import MarcoError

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
