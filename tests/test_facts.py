"""marco_asp/solving/facts/: every predicate of the schema goes to a clingo symbol and back,
and text written by hand is read by clingo's parser and checked against the schema."""

from __future__ import annotations

import dataclasses
import typing

import clingo
import pytest

from marco_asp.errors import MarcoError
from marco_asp.solving import facts as F

#: a sample value for each field type (What gets each of its kinds in turn)
WHATS = [
    F.Obj("chair"),
    F.Floor("blue"),
    F.Pic("fish"),
    F.Thing("intersection"),
    F.Between(F.Obj("lamp"), F.Thing("end")),
]


def sample(tp, i: int):
    if tp is int:
        return 2 + i
    if tp is str:
        return ["left", "here", "turn", "blue"][i % 4]
    if tp is F.What:
        return WHATS[i % len(WHATS)]
    return tp(*[sample(t, i + j) for j, t in enumerate(_types(tp))])


def _types(cls):
    hints = typing.get_type_hints(cls)
    return [hints[f.name] for f in dataclasses.fields(cls)]


@pytest.mark.parametrize("signature", sorted(F.PREDICATES), ids=lambda s: f"{s[0]}/{s[1]}")
def test_every_predicate_goes_to_a_symbol_and_back(signature):
    cls = F.PREDICATES[signature]
    for i in range(len(WHATS)):
        fact = cls(*[sample(t, i + j) for j, t in enumerate(_types(cls))])
        sym = fact.symbol()
        assert (sym.name, len(sym.arguments)) == signature
        assert F.decode(sym) == fact
        # and through the text edge: clingo's own parser reads what str() writes
        assert F.from_text(f"{fact}.") == [fact]


def test_a_symbol_outside_the_schema_is_refused():
    with pytest.raises(F.FactError, match="no predicate teleport/1"):
        F.decode(clingo.parse_term("teleport(p(1,1))"))
    with pytest.raises(F.FactError, match="is not s"):
        F.decode(clingo.parse_term("step(1,turn)"))


@pytest.mark.parametrize(
    "text, problem",
    [
        ("sentence(1). teleport(3).", "line 1: teleport(3): no predicate teleport/1"),
        ("sentence(1).\nreading(1,1,C) :- cost(C).", "line 2: not a fact"),
        ("sees(v(1,1,1),floor(F),front).", "not a ground fact"),
        ("sentence(1", "syntax error"),
    ],
)
def test_hand_written_facts_are_checked(text, problem):
    with pytest.raises(MarcoError, match=problem.replace("(", r"\(").replace(")", r"\)")):
        F.from_text(text)


def test_the_front_end_hands_over_typed_facts():
    from marco_asp.language import parse_text

    result = parse_text("go down the blue hall to the lamp. turn left.")
    facts = result.facts()
    assert all(type(f) in F.PREDICATES.values() for f in facts)
    assert F.Sees(F.ViewId(1, 1, 1), F.Floor("blue"), "front") in facts
    assert F.Direction(F.StepId(2, 1, 1), "left") in facts
    # the text edge prints exactly these facts
    assert F.from_text(result.facts_text()) == facts
    assert {F.sentence_of(f) for f in facts} == {1, 2}
