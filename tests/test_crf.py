"""The CRF front end (marco_asp/crf, asp/crf_decode.lp): labels derived from gold paths,
the map-constrained decoding, the model file, the rule baseline.

Every test uses invented sentences on COMB (tests/asp_maps.py; the train-crf command
those of tests/tiny_corpus.py, on its own small map):

        x=0       x=1       x=2       x=3       x=4       x=5
 y=0    A ------- B ------- L ------- Z ------- o ------- F
          blue      blue      blue      brick     brick   (sofa)
                  |       (lamp)     |(easel)
                  | wood             | wood
 y=1              G                  H (chair)

Facing 90 (east) from A, the right side opens at B and at Z (south, heading 180).
"""

from __future__ import annotations

import subprocess
import sys

import pytest

from asp_facts import PIGEONS
from asp_maps import MA, MB, MZ, comb
from marco_asp import ASP_DIR
from marco_asp.errors import MarcoError
from marco_asp.experiments.front_ends import consistent
from marco_asp.language.tagging.baseline import baseline_labels
from marco_asp.language.tagging.derive import derive_spans, gold_actions
from marco_asp.language.tagging.inventory import bio, chunks
from marco_asp.language.tagging.model import CrfModel, train
from marco_asp.language.tagging.tagger import distinct, labelled_result
from marco_asp.language.tagging.tokens import sentence_tokens
from marco_asp.solving.planner import Planner
from marco_asp.world.simulator import Pose


def _spans(text, path):
    toks = sentence_tokens(text)
    return [
        (a, " ".join(t.word for t in toks[s:e])) for a, s, e in derive_spans(toks, path, comb())
    ]


def test_gold_actions_compress_turns_and_travels():
    path = [(0, 0, -1), (0, 0, 90), (1, 0, 90), (2, 0, 90), (2, 0, 180), (2, 0, 270)]
    acts = gold_actions(path)
    assert [(a.kind, a.arg) for a in acts] == [("orient", None), ("travel", 2), ("turn", "around")]


def test_derived_labels_count_then_turn():
    # A east one block to B, then right (south): two clauses, "and" outside both
    path = [(0, 0, 90), (1, 0, 90), (1, 0, 180)]
    assert _spans("walk forward one block and turn right", path) == [
        ("TRAVEL_COUNT", "walk forward one block"),
        ("TURN_RIGHT", "turn right"),
    ]


def test_derived_labels_take_the_second_right():
    # past B's right to Z's, then turn onto it: one action, their GHR2
    path = [(0, 0, 90), (1, 0, 90), (2, 0, 90), (3, 0, 90), (3, 0, 180)]
    assert _spans("take the second right", path) == [("TAKE_RIGHT", "take the second right")]


def test_derived_labels_leave_an_unsaid_turn_unlabelled():
    # the follower faces the wall (180) and turns left before walking: the turn is
    # implicit (no words for it), the travel ends at the lamp
    path = [(0, 0, 180), (0, 0, 90), (1, 0, 90), (2, 0, 90)]
    assert _spans("walk to the lamp", path) == [("TRAVEL_UNTIL", "walk to the lamp")]


def test_derived_labels_check_against_the_gold_path():
    planner = Planner(comb())
    path = [(0, 0, 90), (1, 0, 90), (2, 0, 90), (3, 0, 90), (3, 0, 180)]
    toks = sentence_tokens("take the second right")
    labels = bio(len(toks), derive_spans(toks, path, comb()))
    assert consistent(planner, toks, labels, path)
    wrong = bio(len(toks), [("TURN_LEFT", 0, len(toks))])
    assert not consistent(planner, toks, wrong, path)


def test_chunks_read_bio_back():
    labels = bio(6, [("TURN_LEFT", 0, 2), ("TRAVEL", 3, 6)])
    assert labels[2] == "O" and labels[3] == "B-TRAVEL"
    assert [(c.action, c.start, c.end) for c in chunks(labels)] == [
        ("TURN_LEFT", 0, 2),
        ("TRAVEL", 3, 6),
    ]


def test_illegal_best_labelling_loses_to_legal_second_best():
    # "walk forward nine blocks to the easel" from A facing east: read as nine blocks
    # (the best, cost 0) it cannot be carried out (five segments to the hall's end);
    # read as travel to the easel (cost 20) it stops at Z.
    toks = sentence_tokens("walk forward nine blocks to the easel")
    n = len(toks)
    nine = bio(n, [("TRAVEL_COUNT", 0, n)])
    easel = bio(n, [("TRAVEL_UNTIL", 0, n)])
    facts = labelled_result([(toks, [(nine, 0), (easel, 20)])])
    start = Pose(MA, 90)
    decoding = Planner(comb(), extra_files=[ASP_DIR / "crf_decode.lp"]).solve(facts, start)
    assert decoding.chosen == {1: 2} and decoding.final == Pose(MZ, 90)
    # without the decoding module, recovery's relaxed travel (cost 6) beats the gap of 20
    plain = Planner(comb()).solve(facts, start)
    assert plain.chosen == {1: 1}


def test_legality_does_not_override_the_score_when_both_are_legal():
    toks = sentence_tokens("walk forward one block to the easel")
    n = len(toks)
    one = bio(n, [("TRAVEL_COUNT", 0, n)])
    easel = bio(n, [("TRAVEL_UNTIL", 0, n)])
    facts = labelled_result([(toks, [(one, 0), (easel, 20)])])
    plan = Planner(comb(), extra_files=[ASP_DIR / "crf_decode.lp"]).solve(facts, Pose(MA, 90))
    assert plan.chosen == {1: 1} and plan.final == Pose(MB, 90)


_TINY = [
    ("turn left", [("TURN_LEFT", 0, 2)]),
    ("turn right", [("TURN_RIGHT", 0, 2)]),
    ("walk forward two blocks", [("TRAVEL_COUNT", 0, 4)]),
    ("turn left and walk forward one block", [("TURN_LEFT", 0, 2), ("TRAVEL_COUNT", 3, 7)]),
    ("go to the lamp", [("TRAVEL_UNTIL", 0, 4)]),
    ("walk to the end of the hall", [("TRAVEL_END", 0, 7)]),
]


def _tiny_examples():
    out = []
    for text, spans in _TINY:
        toks = sentence_tokens(text)
        out.append((toks, bio(len(toks), spans)))
    return out


def test_model_saved_and_loaded_tags_alike(tmp_path):
    path = tmp_path / "tiny.crfsuite"
    trained = train(_tiny_examples(), path)
    loaded = CrfModel.load(path)
    toks = sentence_tokens("turn right and walk forward two blocks")
    assert loaded.tag(toks) == trained.tag(toks)
    best = loaded.nbest(toks, 5)
    # the k-best Viterbi's first answer is crfsuite's own, the rest score no better
    assert best[0][0] == loaded.tag(toks)
    assert [s for _, s in best] == sorted((s for _, s in best), reverse=True)
    assert len({tuple(lab) for lab, _ in best}) == len(best)
    assert chunks(best[0][0])[0].action == "TURN_RIGHT"
    cands = distinct(toks, best)
    assert cands[0][1] == 0 and all(c >= 0 for _, c in cands)


def test_nbest_is_the_exact_k_best_of_every_labelling(tmp_path):
    """The lazy-merge k-best Viterbi against scoring every labelling of a short
    sentence by the model's own weights."""
    from itertools import product

    model = train(_tiny_examples(), tmp_path / "tiny.crfsuite")
    toks = sentence_tokens("turn right twice")
    nodes = model._node_scores(toks)
    index = {y: i for i, y in enumerate(model.labels)}

    def score(seq):
        total = nodes[0][index[seq[0]]]
        for t in range(1, len(seq)):
            # added in the decoder's order, so equal labellings compare equal
            step = model.transitions.get((seq[t - 1], seq[t]), 0.0)
            total = total + step + nodes[t][index[seq[t]]]
        return total

    every = sorted(
        ((score(seq), seq) for seq in product(model.labels, repeat=len(toks))), reverse=True
    )
    best = model.nbest(toks, 12)
    assert [tuple(lab) for lab, _ in best] == [seq for _, seq in every[:12]]
    assert [s for _, s in best] == pytest.approx([s for s, _ in every[:12]])


def test_missing_and_corrupt_model_files_are_clear_errors(tmp_path):
    with pytest.raises(MarcoError, match="no such file"):
        CrfModel.load(tmp_path / "absent.crfsuite")
    bad = tmp_path / "bad.crfsuite"
    bad.write_text("not a model\n")
    with pytest.raises(MarcoError, match="not a crfsuite model"):
        CrfModel.load(bad)
    run = subprocess.run(
        [
            sys.executable,
            "-m",
            "marco_asp.cli",
            "follow",
            "--map",
            "maps/demo.yaml",
            "--start",
            "1",
            "turn left",
            "--front-end",
            "crf",
            "--crf-model",
            str(bad),
        ],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 2
    assert run.stderr.strip().count("\n") == 0 and "not a crfsuite model" in run.stderr


def test_rule_baseline_reads_sides_ordinals_and_a_final_landmark():
    def spans(text):
        toks = sentence_tokens(text)
        return [
            (c.action, " ".join(t.word for t in toks[c.start : c.end]))
            for c in chunks(baseline_labels(toks))
        ]

    assert spans("take the second left") == [("TAKE_LEFT", "take the second left")]
    assert spans("turn right, then walk to the lamp") == [
        ("TURN_RIGHT", "turn right"),
        ("TRAVEL_UNTIL", "walk to the lamp"),
    ]
    # "end" three tokens before "left": go to the end, then turn onto the left
    assert spans("go to the end and turn left") == [("TAKE_LEFT", "turn left")]


def test_exact_and_overlap_match():
    from marco_asp.language.tagging.measures import match_scores

    ref = bio(8, [("TURN_LEFT", 0, 2), ("TRAVEL_COUNT", 3, 8)])
    pred = bio(8, [("TURN_LEFT", 0, 2), ("TRAVEL_COUNT", 4, 8), ("FACE", 2, 3)])
    s = match_scores([(ref, pred)])
    assert s["exact"]["precision"] == pytest.approx(1 / 3) and s["exact"]["recall"] == 0.5
    assert s["overlap"]["precision"] == pytest.approx(2 / 3) and s["overlap"]["recall"] == 1.0


@pytest.mark.parametrize(
    "text, action, end",
    [
        ("walk past the lamp", "TRAVEL_UNTIL", MZ),  # just past L (2,0): Z
        ("walk forward two alleys", "TRAVEL_UNTIL", MZ),  # side halls at B and Z
        ("walk to the second intersection", "TRAVEL_UNTIL", MZ),
        ("walk forward two blocks to the lamp", "TRAVEL_COUNT", (2, 0)),
        ("walk to the end of the hall", "TRAVEL_END", (5, 0)),
    ],
)
def test_label_arguments_come_from_the_chunk(text, action, end):
    toks = sentence_tokens(text)
    labels = bio(len(toks), [(action, 0, len(toks))])
    facts = labelled_result([(toks, [(labels, 0)])])
    plan = Planner(comb()).solve(facts, Pose(MA, 90))
    assert plan.final == Pose(end, 90)


def test_train_crf_command_on_invented_sentences(tmp_path):
    from tiny_corpus import write_corpus

    # tests/tiny_corpus.py: five sentences on a map of four places, maps beside the file
    corpus = write_corpus(tmp_path, ("tiny",)) / "sail" / "SingleSentence.tiny.xml"
    out = tmp_path / "tiny.crfsuite"
    run = subprocess.run(
        [sys.executable, "-m", "marco_asp.cli", "train-crf", str(corpus), "-o", str(out)],
        capture_output=True,
        text=True,
    )
    assert run.returncode == 0, run.stderr
    # the model is the result; what is said about it is a note on stderr
    assert run.stdout == "" and "trained on 5 sentences" in run.stderr and out.is_file()
    toks = sentence_tokens("turn right")
    assert chunks(CrfModel.load(out).tag(toks))[0].action == "TURN_RIGHT"
    missing = subprocess.run(
        [
            sys.executable,
            "-m",
            "marco_asp.cli",
            "train-crf",
            str(corpus),
            "-o",
            str(tmp_path / "no" / "m.crfsuite"),
        ],
        capture_output=True,
        text=True,
    )
    assert missing.returncode == 2 and "does not exist" in missing.stderr


def test_compare_table_shows_every_front_end_and_what_inference_adds():
    from marco_asp.experiments.front_ends import format_text

    m = {"exact": {"f1": 0.5}, "overlap": {"f1": 0.75}}
    row = {
        "test_map": "l",
        "annotated": 1,
        "sentences": 2,
        "follow_through": 0.5,
        "single_full": 0.6,
        "single_n": 10,
        "single_inference_gain": 0.1,
        "single_ablation_n": 10,
        "paragraph_full": 0.3,
        "paragraph_n": 5,
        "paragraph_inference_gain": -0.2,
        "paragraph_ablation_n": 2,
    }
    result = {
        "consistency": {
            "grid": {"sentences": 2, "consistent": 1},
            "l": {"sentences": 2, "consistent": 1},
        },
        "rows": [
            dict(row, front_end="grammar", trained_on=None),
            dict(row, front_end="crf", trained_on="grid", match=m, match_viterbi=m),
            dict(
                row,
                front_end="baseline",
                trained_on=None,
                match={"exact": None, "overlap": {"f1": 0.25}},
            ),
        ],
    }
    text = format_text(result)
    assert "crf (trained on grid)" in text and "60.0% (10) +10.0" in text and "25.0%" in text
    assert "30.0% (5) -20.0 [first 2]" in text
    assert "grid 1/2, l 1/2" in text
    assert "stopped by the time limit (the default, wall clock): none" in text
    result["rows"][1].update(paragraph_stopped=3, paragraph_ablation_stopped=1)
    result["time_limit"] = 20
    assert "(20 s, wall clock): l crf paragraph 3 (+1 explicit-only)" in format_text(result)


def test_compare_table_without_ablation_has_no_inference_columns():
    """--without-ablation runs the full rules only: no empty '+inference' columns, no
    note explaining them."""
    from marco_asp.experiments.front_ends import format_markdown, format_text

    row = {"test_map": "l", "front_end": "grammar", "trained_on": None, "follow_through": 0.5}
    row.update(single_full=0.6, single_n=10, paragraph_full=0.3, paragraph_n=5)
    result = {
        "consistency": {m: {"sentences": 2, "consistent": 1} for m in ("grid", "l")},
        "rows": [row],
        "variants": ["full"],
    }
    for table in (format_text(result), format_markdown(result)):
        assert "inference" not in table and "single (n)" in table and "60.0% (10)" in table
    result["variants"] = ["full", "explicit_only"]
    assert "single (n) +inference" in format_text(result)


def test_stopped_runs_counts_the_runs_flagged_stopped_not_their_messages():
    from marco_asp.experiments.front_ends import stopped_runs

    def run(stopped, error=None):
        return {"details": {"stopped": stopped}, "error": error}

    # the flag decides, whatever the message says
    report = {
        "items": [
            {"runs": [run(False), run(True)]},
            {
                "runs": [
                    run(True, "no plan: no plan found within 10 s"),
                    run(False, "no plan: the time limit is not what ended it"),
                    {"details": {}, "error": None},
                ]
            },
        ]
    }
    assert stopped_runs(report) == 2


def test_a_run_the_time_limit_cut_is_flagged_stopped_and_a_finished_one_is_not(tmp_path):
    """The flag comes from the planner (the search did not finish), not from text."""
    from marco_asp.followers.asp import AspFollower

    rules = tmp_path / "rules"
    rules.mkdir()
    (rules / "pigeons.lp").write_text(PIGEONS, encoding="utf-8")
    (rules / "variants.yaml").write_text(
        "full: {base: full}\nhard: {base: full, add: [pigeons]}\n", encoding="utf-8"
    )
    m = comb()
    start = Pose(next(iter(sorted(m.places))), 90)
    for variant, stopped in (("full", False), ("hard", True)):
        follower = AspFollower(rules=str(rules), variant=variant, time_limit=0.5, cache=False)
        outcome = follower.follow_text(follower.planner(m), "turn left", start)
        assert outcome.details["stopped"] is stopped, variant
        assert (outcome.error is None) is not stopped


@pytest.mark.parametrize(
    "variant, end",
    [
        ("full", Pose(MB, 180)),  # implicit travel to B
        ("explicit_only", Pose(MA, 180)),
    ],
)  # turns where it is
def test_ablation_variants_apply_to_a_tagging_front_end(variant, end):
    from marco_asp.followers.asp import AspFollower

    follower = AspFollower(front_end="baseline", variant=variant, cache=False)
    planner = follower.planner(comb())
    assert any(f.name == "crf_decode.lp" for f in planner.files)
    outcome = follower.follow_text(planner, "turn right", Pose(MA, 90))
    assert outcome.error is None and outcome.final == end
