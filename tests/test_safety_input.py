"""Bad input is one bounded error line: YAML alias bombs, huge maps and files, map names
that are paths, coordinates out of range, gold paths off the map, bytes that are not
UTF-8, deep nesting, scripts in rule files.  The maps are tiny: ``(0,0) --blue-- (1,0)`` unless drawn otherwise.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from marco_asp.cli import main
from marco_asp.errors import MarcoError

TINY_YAML = (
    "name: tiny\nplaces:\n  - {at: [0, 0], position: 1}\n  - {at: [1, 0]}\n"
    "segments:\n  - {from: [0, 0], to: [1, 0], floor: blue}\n"
)


def _write(tmp_path: Path, name: str, text: str | bytes) -> Path:
    p = tmp_path / name
    if isinstance(text, bytes):
        p.write_bytes(text)
    else:
        p.write_text(text, encoding="utf-8")
    return p


def _cli_error(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("marco-asp: error: "), err[:300]
    assert len(err) < 400, err[:300]
    return err


def _alias_bomb(levels: int = 9) -> str:
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x]"]
    for i in range(1, levels + 1):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]")
    lines.append(f"name: *a{levels}")
    return "\n".join(lines) + "\nplaces: []\nsegments: []\n"


def test_a_yaml_alias_bomb_map_is_refused_at_once(tmp_path, capsys):
    bomb = _write(tmp_path, "bomb.yaml", _alias_bomb())
    assert bomb.stat().st_size < 2000
    # refused by its aliases, before any expansion (expanded, it took 100 s and 11 GB)
    err = _cli_error(capsys, ["view", "--map", str(bomb), "--at", "0,0", "--heading", "0"])
    assert "aliases" in err and "bomb.yaml" in err


def test_an_alias_bomb_in_variants_yaml_is_refused(tmp_path):
    from marco_asp.solving.rules import load_variants

    _write(tmp_path, "variants.yaml", "x: &a {modules: [world]}\ny: *a\n")
    with pytest.raises(MarcoError, match="aliases"):
        load_variants(tmp_path)


def test_error_messages_trim_long_values(tmp_path, capsys):
    m = _write(tmp_path, "m.yaml", TINY_YAML.replace("floor: blue", "floor: " + "q" * 100_000))
    err = _cli_error(capsys, ["view", "--map", str(m), "--at", "0,0", "--heading", "0"])
    assert "unknown floor" in err


def test_rendering_a_map_spanning_10_to_the_8_is_small(tmp_path):
    from marco_asp.replay.render import render_svg
    from marco_asp.world.maps import load_map

    m = load_map(
        _write(
            tmp_path,
            "wide.yaml",
            (
                "name: wide\nplaces:\n  - {at: [0, 0]}\n  - {at: [1, 0]}\n  - {at: [100000000, 0]}\n"
                "segments:\n  - {from: [0, 0], to: [1, 0], floor: blue}\n"
            ),
        )
    )
    # drawn by its places, not allocated by its coordinate span (which ran out of memory)
    svg = render_svg(m)
    assert len(svg) < 100_000


def test_a_map_above_the_size_bound_is_one_error(tmp_path, capsys):
    from marco_asp.io.limits import MAX_PLACES

    n = int(MAX_PLACES**0.5) + 2  # an n x n grid of places, no segments
    places = "".join(f"  - {{at: [{x}, {y}]}}\n" for x in range(n) for y in range(n))
    big = _write(tmp_path, "big.yaml", f"name: big\nplaces:\n{places}segments: []\n")
    err = _cli_error(capsys, ["view", "--map", str(big), "--at", "0,0", "--heading", "0"])
    assert f"more than {MAX_PLACES} places" in err


def test_a_file_over_the_size_cap_is_refused_unread(tmp_path, capsys):
    from marco_asp.io.limits import MAX_BYTES

    big = tmp_path / "huge.yaml"
    with open(big, "wb") as fh:
        fh.truncate(MAX_BYTES["map"] + 1)  # sparse: no time spent writing it
    err = _cli_error(capsys, ["view", "--map", str(big), "--at", "0,0", "--heading", "0"])
    assert "MB allowed for a map file" in err


@pytest.mark.parametrize("name", ["../../../../x", "/etc/passwd", "..", "a/b", "grid.xml"])
def test_map_names_in_corpus_files_are_plain_names(tmp_path, name):
    from marco_asp.world.corpus import load_corpus

    corpus = _write(
        tmp_path,
        "SingleSentence.x.xml",
        (
            f'<examples><example id="1-1" map="{name}"><instruction>turn left</instruction>'
            "<path>[(0, 0, 90), (0, 0, 0)]</path></example></examples>"
        ),
    )
    with pytest.raises(MarcoError, match="not a plain map name"):
        load_corpus(corpus)


def test_find_map_refuses_a_path(tmp_path):
    from marco_asp.world.maps import find_map

    with pytest.raises(MarcoError, match="not a plain name"):
        find_map("../maps/demo", tmp_path)


@pytest.mark.parametrize(
    "at, message",
    [
        ("[4294967300, 0]", "out of range"),
        ("[1.5, 0]", "bad coordinates"),
        ("[true, 0]", "bad coordinates"),
        ("['1e3', 0]", "bad coordinates"),
    ],
)
def test_map_coordinates_are_32_bit_integers(tmp_path, at, message):
    from marco_asp.world.maps import load_map

    m = _write(tmp_path, "m.yaml", TINY_YAML.replace("[1, 0]}", at + "}", 1))
    with pytest.raises(MarcoError, match=message):
        load_map(m)


def test_xml_coordinates_beyond_32_bits_are_refused(tmp_path):
    from marco_asp.world.maps import load_map

    m = _write(tmp_path, "m.xml", '<map><node x="4294967300" y="0"/></map>')
    with pytest.raises(MarcoError, match="out of range"):
        load_map(m)


def _tiny_corpus(tmp_path, path: str, kind: str = "SingleSentence", end: str = "") -> Path:
    _write(tmp_path, "tiny.yaml", TINY_YAML)
    return _write(
        tmp_path,
        f"{kind}.tiny.xml",
        (
            f'<examples><example id="1-1" map="tiny" {end}><instruction>go forward</instruction>'
            f"<path>{path}</path></example></examples>"
        ),
    )


def test_a_gold_path_with_an_illegal_step_is_refused(tmp_path, capsys):
    # (0,0) -> (0,1): no segment there
    corpus = _tiny_corpus(tmp_path, "[(0, 0, 180), (0, 1, 180)]")
    err = _cli_error(capsys, ["evaluate", str(corpus), "--maps", str(tmp_path)])
    assert "entry 1-1" in err and "on the map" in err
    corpus = _tiny_corpus(tmp_path, "[(0, 0, 90), (1, 0, 90), (0, 0, 90), (2, 0, 90)]")
    _cli_error(capsys, ["evaluate", str(corpus), "--maps", str(tmp_path)])


def test_a_paragraph_end_off_the_map_is_refused(tmp_path, capsys):
    corpus = _tiny_corpus(
        tmp_path, "[(0, 0, 90), (1, 0, 90)]", kind="Paragraph", end='start="(0, 0)" end="(7, 7)"'
    )
    err = _cli_error(capsys, ["evaluate", str(corpus), "--maps", str(tmp_path)])
    assert "end (7, 7) is not a place" in err


def test_a_non_utf8_map_or_rule_file_is_one_error_line(tmp_path, capsys):
    m = _write(tmp_path, "m.yaml", TINY_YAML.encode() + b"# caf\xe9\n")
    err = _cli_error(capsys, ["view", "--map", str(m), "--at", "0,0", "--heading", "0"])
    assert "not UTF-8" in err and "line 7" in err
    rules = tmp_path / "rules"
    rules.mkdir()
    _write(rules, "extra.lp", b"% caf\xe9\n")
    _write(rules, "variants.yaml", "full: {base: full, add: [extra]}\n")  # a new module
    good = _write(tmp_path, "good.yaml", TINY_YAML)
    err = _cli_error(
        capsys,
        [
            "follow",
            "--map",
            str(good),
            "--start",
            "1",
            "--heading",
            "90",
            "--rules",
            str(rules),
            "turn left",
        ],
    )
    assert "extra.lp" in err and "not UTF-8" in err


@pytest.mark.parametrize("depth", [65, 20_000])
def test_deeply_nested_yaml_or_json_is_one_error_line(tmp_path, capsys, depth):
    """Checked by behaviour (exit 2, one line naming the file, nothing written), not by
    wording: PyYAML 6.0.5's libyaml refuses 20,000 levels with its own message before
    limits.py's depth check sees them, 6.0.3's lets the check speak."""
    deep = _write(tmp_path, "m.yaml", "a: " + "[" * depth + "]" * depth + "\n")
    out = tmp_path / "v.json"
    err = _cli_error(
        capsys, ["view", "--map", str(deep), "--at", "0,0", "--heading", "0", "--json", str(out)]
    )
    assert str(deep) in err and not out.exists()
    report = _write(tmp_path, "r.json", "[" * 100_000 + "]" * 100_000)
    err = _cli_error(capsys, ["report", str(report), "-o", str(tmp_path / "out")])
    assert str(report) in err
    assert not (tmp_path / "out").exists()


def test_yaml_nesting_over_the_limit_is_refused_by_the_depth_check(tmp_path):
    """65 levels: well inside libyaml's own limit, so the refusal is limits.py's."""
    from marco_asp.io.limits import MAX_DEPTH, load_yaml

    text = "a: " + "[" * (MAX_DEPTH + 1) + "]" * (MAX_DEPTH + 1) + "\n"
    with pytest.raises(MarcoError, match=f"m.yaml: line 1: YAML nested more than {MAX_DEPTH}"):
        load_yaml(text, "m.yaml")
    assert load_yaml("a: " + "[" * (MAX_DEPTH - 1) + "]" * (MAX_DEPTH - 1), "m.yaml")


def test_coverage_json_into_a_missing_folder_fails_before_the_work(tmp_path, capsys, monkeypatch):
    from marco_asp.cli.commands import coverage

    def measure(*args, **kwargs):
        raise AssertionError("the corpus was parsed before the output was checked")

    monkeypatch.setattr(coverage, "measure", measure)
    corpus = _tiny_corpus(tmp_path, "[(0, 0, 90), (1, 0, 90)]")
    err = _cli_error(capsys, ["coverage", str(corpus), "--json", str(tmp_path / "no" / "c.json")])
    assert "does not exist" in err


def test_a_script_block_in_a_rule_file_is_refused_by_name(tmp_path, capsys):
    rules = tmp_path / "rules"
    rules.mkdir()
    _write(rules, "extra.lp", "% runs Python\n#script (python)\nimport os\n#end.\n")
    _write(rules, "variants.yaml", "full: {base: full, add: [extra]}\n")  # a new module
    good = _write(tmp_path, "good.yaml", TINY_YAML)
    err = _cli_error(
        capsys,
        [
            "follow",
            "--map",
            str(good),
            "--start",
            "1",
            "--heading",
            "90",
            "--rules",
            str(rules),
            "turn left",
        ],
    )
    assert "extra.lp: line 2: #script blocks are not allowed" in err


def test_a_commented_out_script_is_not_refused():
    from marco_asp.solving.rules import _SCRIPT_RE, _strip_comments

    assert not _SCRIPT_RE.search(_strip_comments("% #script (python)\n%* #script *%\na.\n"))


def test_an_unknown_map_names_its_corpus_file_and_entry(tmp_path, capsys):
    corpus = _write(
        tmp_path,
        "SingleSentence.x.xml",
        (
            '<examples><example id="9-3" map="nowhere"><instruction>turn left</instruction>'
            "<path>[(0, 0, 90), (0, 0, 0)]</path></example></examples>"
        ),
    )
    err = _cli_error(capsys, ["evaluate", str(corpus), "--maps", str(tmp_path)])
    assert "SingleSentence.x.xml: entry 9-3" in err and "no map named 'nowhere'" in err
