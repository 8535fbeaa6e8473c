"""compare: pairing two runs by instruction, won/lost, the test ablate uses, refusals."""

from __future__ import annotations

import json
import re

import pytest

from marco_asp.cli import main
from marco_asp.errors import MarcoError
from marco_asp.experiments import ablation, compare
from marco_asp.experiments.evaluation import evaluate_files


def _item(iid, m, director, successes, file="/a/f.xml", text="go forward"):
    heads = (0, 90, 180, 270)[: len(successes)]
    runs = [
        {"start": [1, 1, h], "final": [1, 1, h], "success": bool(s), "actions": []}
        for h, s in zip(heads, successes)
    ]
    return {
        "id": iid,
        "task": "paragraph",
        "map": m,
        "director": director,
        "file": file,
        "text": text,
        "start": [1, 1, -1],
        "success": sum(successes) / len(successes),
        "runs": runs,
    }


def _pair():
    base = {
        "follower": "asp",
        "options": {"variant": "full"},
        "files": ["/a/f.xml"],
        "items": [
            _item("1", "grid", "EDA", [1, 1, 1, 1]),
            _item("2", "grid", "KXP", [0, 0, 0, 0]),
            _item("3", "l", "EDA", [1, 0, 1, 0], text="  a   long\ntext " + "word " * 40),
            _item("4", "l", "KXP", [1, 1, 1, 1]),
        ],
    }
    new = {
        "follower": "asp",
        "options": {"variant": "mine", "rules": "r/"},
        "files": ["/b/f.xml"],
        "items": [
            _item("1", "grid", "EDA", [1, 1, 1, 1], file="/b/f.xml"),
            _item("2", "grid", "KXP", [1, 1, 1, 0], file="/b/f.xml"),
            _item("3", "l", "EDA", [0, 0, 0, 0], file="/b/f.xml"),
            _item("4", "l", "KXP", [1, 1, 1, 1], file="/b/f.xml"),
        ],
    }
    return base, new


def test_pairs_by_instruction_and_lists_flips():
    base, new = _pair()
    r = compare.compare_reports(base, new)
    t = r["test"]
    assert (t["unit"], t["n"], t["won"], t["lost"], t["tied"]) == ("instruction", 4, 1, 1, 2)
    # differences +3/4 and -1/2: the four sign patterns give |sum| 1/4 or 5/4: p = 1
    assert t["p"] == 1.0
    assert [f["id"] for f in r["won"]] == ["2"] and [f["id"] for f in r["lost"]] == ["3"]
    lost = r["lost"][0]
    assert (lost["base"], lost["new"]) == (0.5, 0.0)
    assert lost["text"].startswith("a long text word") and lost["text"].endswith("…")
    assert len(lost["text"]) <= compare.TEXT_WIDTH
    groups = {(g["map"], g["director"]): g for g in r["groups"]}
    assert groups[("grid", "all")]["difference"] == pytest.approx(0.375)
    assert groups[("l", "all")]["difference"] == pytest.approx(-0.25)
    assert (groups[("all", "KXP")]["n"], groups[("all", "KXP")]["won"]) == (2, 1)
    assert groups[("all", "all")]["new"] == pytest.approx((1 + 0.75 + 0 + 1) / 4)
    assert r["option_differences"] == ["rules: (unset) -> r/", "variant: full -> mine"]
    text = compare.format_text(r)
    assert "options differ: rules: (unset) -> r/; variant: full -> mine" in text
    assert "won (1 instructions)" in text and "lost (1 instructions)" in text


def test_p_value_is_ablates_for_the_same_pair(corpus_dir, maps_dir):
    """Real runs of two followers on one corpus file: compare and ablate agree."""
    path = [str(corpus_dir / "oracle" / "dev-fold0.ccgsettrc")]
    stay = evaluate_files(path, str(maps_dir), follower="stay", jobs=1, limit=14)
    gold = evaluate_files(path, str(maps_dir), follower="gold", jobs=1, limit=14)
    r = compare.compare_reports(stay, gold, "stay.json", "gold.json")
    sig = ablation.significance({"full": stay, "gold": gold})["gold"]
    assert r["test"]["p"] == sig["p"] and r["test"]["n"] == sig["n"] == 14
    assert (
        r["test"]["won"]
        == sum(g["success"] > s["success"] for g, s in zip(gold["items"], stay["items"]))
        > 0
    )
    assert r["option_differences"] == ["follower: stay -> gold"]


def test_command_writes_markdown_json_and_the_page_of_flips(tmp_path, corpus_dir, maps_dir, capsys):
    path = [str(corpus_dir / "oracle" / "dev-fold1.ccgsettrc")]
    a, b = tmp_path / "stay.json", tmp_path / "gold.json"
    a.write_text(json.dumps(evaluate_files(path, str(maps_dir), follower="stay", jobs=1, limit=6)))
    gold = evaluate_files(path, str(maps_dir), follower="gold", jobs=1, limit=6)
    b.write_text(json.dumps(gold))
    rc = main(
        [
            "compare",
            str(a),
            str(b),
            "--json",
            str(tmp_path / "c.json"),
            "--markdown",
            str(tmp_path / "c.md"),
            "--html",
            str(tmp_path / "page"),
            "--maps",
            str(maps_dir),
        ]
    )
    assert rc == 0
    out = capsys.readouterr().out
    assert "paired by instruction: n = 6" in out
    data = json.loads((tmp_path / "c.json").read_text())
    assert data["test"]["unit"] == "instruction" and data["test"]["n"] == 6
    md = (tmp_path / "c.md").read_text()
    assert md.startswith("# Comparison:") and f"## Won ({len(data['won'])} instructions)" in md
    page = (tmp_path / "page" / "index.html").read_text()
    flipped = len(data["won"]) + len(data["lost"])
    assert flipped > 0
    # one section per flipped instruction only, each with the base and the new map
    assert len(re.findall(r'<section class="item (won|lost)">', page)) == flipped
    assert page.count("<svg") == 2 * flipped
    assert page.count('class="side"') == 2 * flipped


def test_refuses_runs_that_are_not_comparable(tmp_path, capsys):
    base, new = _pair()
    other = dict(new, files=["/b/g.xml"])
    with pytest.raises(MarcoError, match="different corpus files"):
        compare.compare_reports(base, other)
    fewer = dict(new, items=new["items"][:3])
    with pytest.raises(MarcoError, match="1 instruction.s. in only one of them"):
        compare.compare_reports(base, fewer)
    one_heading = json.loads(json.dumps(new))
    one_heading["items"][0]["runs"] = one_heading["items"][0]["runs"][:1]
    with pytest.raises(MarcoError, match=r"protocol differs on f.xml 1"):
        compare.compare_reports(base, one_heading)
    a, b = tmp_path / "a.json", tmp_path / "b.json"
    a.write_text(json.dumps(base))
    b.write_text(json.dumps(other))
    assert main(["compare", str(a), str(b)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "not comparable" in err[0]
    b.write_text("{}")
    assert main(["compare", str(a), str(b)]) == 2
    assert "not an evaluation report" in capsys.readouterr().err
