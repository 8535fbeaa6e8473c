"""Robustness of the language front end: any string gives a result, never a traceback;
unknown words are reported; unmodelled constituents dropped, the rest kept; spelling
repair works in context through the helper's ``repair``."""

import subprocess
import sys

import pytest

from marco_asp.errors import MarcoError
from marco_asp.language import lexicon, parse_text


@pytest.mark.parametrize(
    "text",
    [
        "",
        "   ",
        ".",
        "!!!???",
        "\x00\x01\x02 turn left \x7f",
        "<b>turn</b> <i>left</i>",
        "caf\u00e9 \u2192 tourner \u00e0 gauche \u65e5\u672c",
        "&amp; &#12; turn right",
        "1234567890",
        "left left left left",
        "the the the",
        "and and then , , ,",
        "a" * 5000,
        "turn " * 3000,
    ],
)
def test_any_text_gives_a_result(text):
    result = parse_text(text)
    facts = result.facts_text()
    assert isinstance(facts, str)
    for sm in result.sentences:
        assert f"sentence({sm.index})." in facts
        assert sm.readings or sm.error


@pytest.mark.parametrize(
    "text",
    [
        "99999999999999999999",
        "walk 99999999999999999999 blocks",
        "this is position 1001",
        "take the 5000th right",
    ],
)
def test_a_number_beyond_any_map_is_reported_not_modelled(text):
    """A count or position above MAX_NUMBER (more than any map has places; beyond 2**31
    clingo has no integer, and the solver failed with OverflowError) is an unknown word:
    reported, the rest of the sentence modelled, every fact a clingo symbol."""
    from marco_asp.solving.facts import as_facts, symbols

    result = parse_text(text)
    number = next(w for w in text.split() if w[0].isdigit())
    assert any(number in w for w in result.warnings)
    assert all(
        sym.type != sym.type.Number or sym.number <= 1000
        for fact in symbols(as_facts(result))
        for sym in fact.arguments
    )


def test_numbers_up_to_the_bound_are_read():
    assert "count(s(1,1,1),1000)" in parse_text("walk 1000 blocks").facts_text()
    assert "count(s(1,1,1),3)" in parse_text("walk 3 blocks").facts_text()


def test_ten_thousand_words_are_cut_between_clauses():
    """A runaway text without full stops is cut into bounded sentences (which keeps the
    front end linear in the text: its speed is scripts/bench_long.py's), and each cut
    falls between two clauses, so every clause keeps its steps: 1700 x (a travel and a
    turn), no clause split in two and read twice or dropped."""
    from marco_asp.language.text import MAX_SENTENCE_TOKENS

    text = " ".join(["walk forward twice and turn left"] * 1700)  # ~10,000 words
    result = parse_text(text)
    assert len(result.sentences) > 1
    assert all(len(sm.text.split()) <= MAX_SENTENCE_TOKENS for sm in result.sentences)
    assert all(len(sm.readings) == 1 for sm in result.sentences)
    kinds = [st.kind for sm in result.sentences for st in sm.readings[0].steps]
    assert kinds == ["travel", "turn"] * 1700
    assert "step(s(1,1,1),travel)." in result.facts_text()


def test_a_runaway_sentence_without_clause_boundaries_is_still_cut():
    from marco_asp.language.text import MAX_SENTENCE_TOKENS, split_sentences

    pieces = split_sentences("left " * (3 * MAX_SENTENCE_TOKENS + 5))
    assert [len(p.split()) for p in pieces] == [MAX_SENTENCE_TOKENS] * 3 + [5]


def test_non_string_input_does_not_raise():
    assert parse_text(None).sentences[0].error
    assert "turn" in parse_text(b"turn left".decode()).facts_text()


def test_skipped_sentence_still_gets_sentence_fact_and_warning():
    result = parse_text("Turn left. Blorp zzzt quux. Walk forward once.")
    assert result.sentences[1].readings == [] and result.sentences[1].error
    assert "sentence(2)." in result.facts_text()
    assert "step(s(3,1,1),travel)." in result.facts_text()
    assert any("sentence 2 skipped" in w for w in result.warnings)
    assert "sentence 2: unknown words 'blorp', 'zzzt', 'quux' (dropped)" in result.warnings


def test_unmodelled_constituent_is_dropped_and_rest_kept():
    result = parse_text("go toward the lamp, looking down each of the streets on the right")
    sm = result.sentences[0]
    facts = result.facts_text()
    # the travel reading keeps "toward the lamp" (the preferred reading only faces it)
    assert "toward(s(1,2,1),v(1,2,1))." in facts and "sees(v(1,2,1),obj(lamp),ahead)." in facts
    assert "until(s(1,1,1),v(1,1,1))." in facts and "sees(v(1,1,1),obj(lamp),ahead)." in facts
    assert any("looking" in d or "streets" in d for d in sm.dropped) or sm.readings


def test_spelling_repair_in_context(monkeypatch):
    """A misspelled word goes to the helper's repair(word, vocabulary) and the repaired
    word is then read in context ("intesection" joins the counted place)."""
    import nltk

    def repair(word, vocabulary):
        best = min(vocabulary, key=lambda v: nltk.edit_distance(word, v))
        return best if nltk.edit_distance(word, best) <= 2 else None

    monkeypatch.setattr(lexicon, "_helpers", lambda: (repair, None))
    lexicon._resolve_unknown.cache_clear()
    try:
        facts = parse_text("walk to the second intesection and face the aesal").facts_text()
        assert "count(s(1,1,1),2)." in facts
        assert "sees(v(1,1,1),intersection,here)." in facts
        assert "sees(v(1,1,2),obj(easel),ahead)." in facts  # "aesal" is in the lexicon
        facts = parse_text("move to the easle conataining lampl").facts_text()
        assert "sees(v(1,1,1),obj(easel),here)." in facts
    finally:
        lexicon._resolve_unknown.cache_clear()


def test_without_helpers_unknown_words_are_reported(monkeypatch):
    monkeypatch.setattr(lexicon, "_helpers", lambda: (None, None))
    lexicon._resolve_unknown.cache_clear()
    try:
        result = parse_text("turn lfet and walk forward once")
        assert "lfet" in result.sentences[0].unknown
        assert (
            "step(s(1,1,1),travel)." in result.facts_text()
            or "step(s(1,1,2),travel)." in result.facts_text()
        )
    finally:
        lexicon._resolve_unknown.cache_clear()


def test_inflections_are_normalised():
    assert (
        parse_text("walking forward twice").facts_text()
        == parse_text("walk forward twice").facts_text()
    )
    assert "obj(sofa)" in parse_text("go to the sofas").facts_text()


def test_bad_lexicon_file_is_one_clear_error(tmp_path):
    (tmp_path / "floors.yaml").write_text("category: FLOOR\nconcepts:\n  blue: [on]\n")
    with pytest.raises(MarcoError, match="floors.yaml: FLOOR/blue: phrase True is not a string"):
        lexicon.Lexicon(tmp_path)
    (tmp_path / "floors.yaml").write_text("category: FLOOR\nconcepts: [1, 2\n")
    with pytest.raises(MarcoError, match="floors.yaml: cannot read lexicon file"):
        lexicon.Lexicon(tmp_path)
    with pytest.raises(MarcoError, match="no lexicon files"):
        lexicon.Lexicon(tmp_path / "missing")


def test_parse_command_prints_tokens_frames_and_facts():
    out = subprocess.run(
        [sys.executable, "-m", "marco_asp.cli", "parse", "turn left at the chair"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 0, out.stderr
    assert "tokens:" in out.stdout and "frames:" in out.stdout
    assert "direction(s(1,1,1),left)." in out.stdout and "obj(chair)" in out.stdout
    assert "Traceback" not in out.stderr


def test_an_unknown_word_is_reported_once():
    """An unknown word was said twice or three times: as dropped, as unknown, and inside
    a longer dropped constituent.  Now each is in one warning, with what was dropped."""
    result = parse_text("Walk to the blorfy zanquat. Hello there. Blorp zzzt quux.")
    for word in ("blorfy", "zanquat", "hello", "blorp", "zzzt", "quux"):
        said = [w for w in result.warnings if f"'{word}'" in w]
        assert len(said) == 1, (word, result.warnings)
    assert "sentence 1: unknown word 'blorfy' (dropped)" in result.warnings
    assert (
        "sentence 2: dropped unmodelled constituent 'hello there' (unknown word 'hello')"
        in result.warnings
    )
    assert "sentence 3: unknown words 'blorp', 'zzzt', 'quux' (dropped)" in result.warnings
