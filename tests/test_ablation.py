"""Table 1 from hand-made reports, the formatting, and the ablate command end to end."""

from __future__ import annotations

import json

import pytest

from marco_asp.cli import main
from marco_asp.errors import MarcoError
from marco_asp.experiments import ablation


def _item(iid, rating, human, successes, file="f.ccgsettrc"):
    runs = [{"start": [1, 1, h], "success": bool(s)} for h, s in zip((0, 90, 180, 270), successes)]
    return {
        "id": iid,
        "file": file,
        "task": "paragraph",
        "rating": rating,
        "human_success": human,
        "success": sum(successes) / len(successes),
        "runs": runs,
    }


def _reports():
    # ratings: two in 5-6, one in 3.5-5, one in 1-2.5 (1.0 is the bin's closed lower end)
    spec = [("a", 5.5, 1.0), ("b", 6.0, 0.8), ("c", 4.0, 0.6), ("d", 1.0, 0.0)]
    full = [[1, 1, 1, 1], [1, 1, 1, 0], [1, 1, 0, 0], [0, 0, 0, 0]]
    worse = [[0, 0, 0, 0], [0, 0, 0, 0], [1, 1, 0, 0], [0, 0, 0, 0]]
    return {
        "full": {"items": [_item(i, r, h, s) for (i, r, h), s in zip(spec, full)]},
        "explicit_only": {"items": [_item(i, r, h, s) for (i, r, h), s in zip(spec, worse)]},
    }


def _by(rows):
    return {(r["variant"], r["bin"]): r for r in rows}


def test_table_rows_human_first_then_variants_with_bins():
    rows = ablation.ablation_table(_reports())
    assert [r["variant"] for r in rows][:4] == ["human"] * 4
    by = _by(rows)
    assert set(b for v, b in by if v == "full") == {"all", "1-2.5", "3.5-5", "5-6"}
    assert "2.5-3.5" not in {r["bin"] for r in rows}  # no item rated there
    assert by[("human", "all")]["success"] == pytest.approx((1.0 + 0.8 + 0.6 + 0.0) / 4)
    assert by[("human", "5-6")]["n"] == 2
    assert by[("human", "5-6")]["success"] == pytest.approx(0.9)
    assert by[("full", "all")]["success"] == pytest.approx((1 + 0.75 + 0.5 + 0) / 4)
    assert by[("full", "5-6")]["success"] == pytest.approx(0.875)
    assert by[("full", "5-6")]["mean_rating"] == pytest.approx(5.75)
    assert by[("full", "5-6")]["runs"] == 8
    assert by[("explicit_only", "5-6")]["success"] == 0.0
    assert by[("explicit_only", "1-2.5")]["n"] == 1
    # standard error over instructions: values 1.0 and 0.75
    assert by[("full", "5-6")]["se"] == pytest.approx(0.125)


def test_significance_against_full_over_the_same_runs():
    rows = ablation.ablation_table(_reports())
    by = _by(rows)
    assert by[("full", "all")]["p"] is None and by[("human", "all")]["p"] is None
    # the unit is the instruction: a (-1) and b (-3/4) differ, c and d tie.  The four sign
    # patterns of (1, 3/4) sum to +-7/4 and +-1/4, so p = 2/4 (7 runs would give 2/2**7)
    assert by[("explicit_only", "all")]["p"] == pytest.approx(0.5)
    assert by[("explicit_only", "all")]["significant"] is False
    # in the 3.5-5 bin the two agree on every run
    assert by[("explicit_only", "3.5-5")]["p"] == 1.0
    sig = ablation.significance(_reports())
    assert sig["explicit_only"]["unit"] == "instruction"
    assert sig["explicit_only"]["n"] == 4
    assert (sig["explicit_only"]["lost"], sig["explicit_only"]["won"]) == (2, 0)
    assert sig["explicit_only"]["against"] == "full"


def test_significance_by_instruction_can_be_significant():
    # 6 instructions all lost by a whole heading set each: p = 2 / 2**6 < 0.05
    spec = [(str(i), 5.5, 1.0) for i in range(6)]
    full = {"items": [_item(i, r, h, [1, 1, 1, 1]) for i, r, h in spec]}
    worse = {"items": [_item(i, r, h, [0, 0, 0, 1]) for i, r, h in spec]}
    by = _by(ablation.ablation_table({"full": full, "explicit_only": worse}))
    assert by[("explicit_only", "all")]["p"] == pytest.approx(2 / 64)
    assert by[("explicit_only", "5-6")]["significant"] is True


def test_unrated_files_have_only_the_all_column_and_no_human_row():
    reports = _reports()
    for r in reports.values():
        for it in r["items"]:
            it["rating"] = it["human_success"] = None
    rows = ablation.ablation_table(reports)
    assert {r["bin"] for r in rows} == {"all"}
    assert [r["variant"] for r in rows] == ["full", "explicit_only"]
    text = ablation.format_text(rows)
    assert "5-6" not in text and "All" in text


def test_text_and_markdown_show_percent_n_and_marker():
    rows = ablation.ablation_table(_reports())
    text = ablation.format_text(rows)
    assert "56.2% (4)" in text  # full, all: 0.5625
    assert "0.500" in text and "*" not in text.split("\n\n")[0]  # not significant
    md = ablation.format_markdown(rows)
    header = md.splitlines()[0]
    assert header == "| variant | All | 1-2.5 | 3.5-5 | 5-6 | p vs baseline |"
    assert md.splitlines()[2].startswith("| human | 60.0% (4) |")


def test_baseline_must_be_run():
    with pytest.raises(MarcoError, match="baseline variant 'other' was not run"):
        ablation.ablation_table(_reports(), baseline="other")


def test_parse_variants():
    assert ablation.parse_variants(None) == list(ablation.DEFAULT_VARIANTS)
    assert ablation.parse_variants("full, mine") == ["full", "mine"]
    assert ablation.parse_variants("+mine,full") == [*ablation.DEFAULT_VARIANTS, "mine"]
    with pytest.raises(MarcoError, match="unknown variant 'mine'"):
        ablation.parse_variants("full,mine", known=["full", "explicit_only"])
    with pytest.raises(MarcoError):
        ablation.parse_variants(",")


def test_run_ablation_on_the_corpus_with_a_baseline_follower(corpus_dir, maps_dir):
    oracle = corpus_dir / "oracle" / "dev-fold0.ccgsettrc"
    result = ablation.run_ablation(
        [str(oracle)], str(maps_dir), ["full", "explicit_only"], jobs=1, limit=12, follower="gold"
    )
    rows = _by(result["table"])
    # the gold follower ignores the variant: both rows agree, and the test says so
    assert rows[("full", "all")]["success"] == rows[("explicit_only", "all")]["success"]
    assert rows[("explicit_only", "all")]["p"] == 1.0
    assert rows[("human", "all")]["n"] == 12
    assert result["reports"]["full"]["options"] == {"variant": "full"}
    assert {"summary", "timing"} <= set(result["reports"]["explicit_only"])
    assert result["significance"]["explicit_only"]["n"] == 12  # instructions, not 48 runs
    assert result["significance"]["explicit_only"]["unit"] == "instruction"


def test_ablate_command_writes_json_markdown_and_plot(tmp_path, corpus_dir, maps_dir, capsys):
    oracle = corpus_dir / "oracle" / "dev-fold1.ccgsettrc"
    out = tmp_path / "ab.json"
    rc = main(
        [
            "ablate",
            str(oracle),
            "--maps",
            str(maps_dir),
            "--follower",
            "stay",
            "--variants",
            "full,no_implicit_turn",
            "--limit",
            "10",
            "--jobs",
            "1",
            "--json",
            str(out),
            "--markdown",
            str(tmp_path / "ab.md"),
            "--plot",
            str(tmp_path / "ab.png"),
            "--save-runs",
            str(tmp_path / "runs"),
        ]
    )
    assert rc == 0
    printed = capsys.readouterr().out
    assert "human" in printed and "no_implicit_turn" in printed
    data = json.loads(out.read_text())
    assert {"table", "significance", "reports"} <= set(data)
    assert {(r["variant"], r["bin"]) for r in data["table"]} >= {("human", "all"), ("full", "all")}
    assert all(set(r) >= {"variant", "bin", "n", "success"} for r in data["table"])
    sig = data["significance"]["no_implicit_turn"]
    assert (sig["unit"], sig["n"], sig["against"]) == ("instruction", 10, "full")
    assert (tmp_path / "ab.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "ab.md").read_text().startswith("| variant | All |")
    run = json.loads((tmp_path / "runs" / "full.json").read_text())
    assert len(run["items"]) == 10
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


@pytest.mark.parametrize(
    "argv, message",
    [
        (["ablate", "nothere.ccgsettrc", "--maps", "."], "nothere.ccgsettrc: no such corpus file"),
        (["ablate", "FILE", "--maps", "/no/such/dir"], "--maps /no/such/dir: no such folder"),
        (["ablate", "FILE", "--maps", "MAPS", "--plot", "x.svg"], "want a .png path"),
        (["ablate", "FILE", "--maps", "MAPS", "--json", "/no/dir/ab.json"], "folder /no/dir"),
    ],
)
def test_bad_input_is_one_line(argv, message, corpus_dir, maps_dir, capsys):
    argv = [
        str(corpus_dir / "oracle" / "dev-fold0.ccgsettrc")
        if a == "FILE"
        else str(maps_dir)
        if a == "MAPS"
        else a
        for a in argv
    ]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1


def test_unknown_variant_fails_before_running(corpus_dir, maps_dir, capsys):
    oracle = corpus_dir / "oracle" / "dev-fold0.ccgsettrc"
    assert main(["ablate", str(oracle), "--maps", str(maps_dir), "--variants", "full,nosuch"]) == 2
    err = capsys.readouterr().err
    assert "unknown variant 'nosuch'" in err and "explicit_only" in err
