"""The result cache: stable keys, invalidation by rule-file content, storage."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from marco_asp.followers import cache as cache_mod
from marco_asp.followers.cache import ResultCache, default_cache, map_digest
from marco_asp.world.maps import Map, Segment

TEXTS = ["turn left", "go down the blue hall to the lamp", "this is position 4"]
STARTS = [(1, 1, 0), (1, 1, 90)]


def _variants(tmp_path: Path) -> dict[str, list[Path]]:
    """Two fake variants sharing world.lp, each with a module of its own."""
    rules = tmp_path / "asp"
    (rules / "infer").mkdir(parents=True)
    files = {
        "world": rules / "world.lp",
        "travel": rules / "infer" / "travel.lp",
        "turn": rules / "infer" / "turn.lp",
    }
    files["world"].write_text("place(P) :- link(P,_,_).\n")
    files["travel"].write_text("implicit(travel) :- step(T).\n")
    files["turn"].write_text("implicit(turn) :- step(T).\n")
    return {
        "with_travel": [files["world"], files["travel"]],
        "with_turn": [files["world"], files["turn"]],
    }


def _tiny_map() -> Map:
    m = Map(name="tiny")
    m.places = {(1, 1): None, (2, 1): "lamp"}
    m.segments = {frozenset(((1, 1), (2, 1))): Segment((1, 1), (2, 1), "blue", None)}
    m.positions = {1: (1, 1)}
    return m


def _keys(c: ResultCache, variants, m) -> dict[tuple, str]:
    return {
        (v, t, s): c.run_key(text=t, map=m, start=s, mode="paragraph", rule_files=files)
        for v, files in variants.items()
        for t in TEXTS
        for s in STARTS
    }


def test_key_is_stable_and_order_independent_in_parts():
    a = ResultCache.key(text="turn left", start=[1, 2, 90], mode="single")
    b = ResultCache.key(mode="single", start=(1, 2, 90), text="turn left")
    assert a == b and len(a) == 64
    assert a != ResultCache.key(text="turn right", start=[1, 2, 90], mode="single")
    assert a != ResultCache.key(text="turn left", start=[1, 2, 0], mode="single")
    assert a != ResultCache.key(text="turn left", start=[1, 2, 90], mode="paragraph")


def test_editing_one_rule_file_invalidates_exactly_its_variants_keys(tmp_path):
    variants = _variants(tmp_path)
    c = ResultCache(tmp_path / "cache")
    m = _tiny_map()
    before = _keys(c, variants, m)
    assert len(set(before.values())) == len(before)  # every run has its own key
    assert _keys(c, variants, m) == before  # recomputing gives the same keys

    travel = variants["with_travel"][1]
    travel.write_text(travel.read_text() + "% a comment is an edit too\n")
    after = _keys(c, variants, m)
    changed = {k for k in before if before[k] != after[k]}
    assert changed == {k for k in before if k[0] == "with_travel"}

    # the shared module: every key changes
    world = variants["with_turn"][0]
    world.write_text(world.read_text() + "link(p(1,1),90,p(2,1)).\n")
    again = _keys(c, variants, m)
    assert all(again[k] != after[k] for k in after)


def test_identical_copy_of_rules_elsewhere_hits_the_same_keys(tmp_path):
    variants = _variants(tmp_path / "a")
    copy = _variants(tmp_path / "b")  # same contents, other folder
    c = ResultCache(tmp_path / "cache")
    m = _tiny_map()
    assert _keys(c, variants, m) == _keys(c, copy, m)


def test_map_content_not_name_or_source_matters(tmp_path):
    m1, m2 = _tiny_map(), _tiny_map()
    m2.source = "/elsewhere/tiny.xml"
    assert map_digest(m1) == map_digest(m2)
    m2.places[(2, 1)] = "chair"
    assert map_digest(m1) != map_digest(m2)
    c = ResultCache(tmp_path)
    assert c.key(map=m1) != c.key(map=m2)


def test_front_end_version_follows_lexicon_and_language_files(tmp_path, monkeypatch):
    (tmp_path / "lexicon").mkdir()
    (tmp_path / "marco_asp" / "language").mkdir(parents=True)
    lex = tmp_path / "lexicon" / "floors.yaml"
    lex.write_text("blue: [blue, navy]\n")
    (tmp_path / "marco_asp" / "language" / "parse.py").write_text("X = 1\n")

    def version():
        return cache_mod.front_end_digest(tmp_path, tmp_path / "lexicon")

    v1 = version()
    assert v1 == version()
    lex.write_text("blue: [blue, navy, azure]\n")
    assert version() != v1
    (tmp_path / "marco_asp" / "language" / "parse.py").write_text("X = 2\n")
    v2 = version()
    assert v2 != v1
    # an unrelated file does not count
    (tmp_path / "notes.txt").write_text("hello")
    v3 = version()
    (tmp_path / "notes.txt").write_text("changed")
    assert version() == v3


def test_get_put_clear_roundtrip(tmp_path):
    c = ResultCache(tmp_path / "cache")
    k = c.key(text="turn left")
    assert c.get(k) is None and k not in c
    value = {"final": [1, 2, 90], "actions": [{"action": "left", "implicit": None}], "ok": True}
    c.put(k, value)
    assert c.get(k) == value and k in c and len(c) == 1
    # no temporary files left behind by the atomic write
    assert [p.name for p in (tmp_path / "cache").rglob("*") if p.is_file()] == [f"{k}.json"]
    # a second cache object on the same directory sees it (another worker process)
    assert ResultCache(tmp_path / "cache").get(k) == value
    c.put(k, {"final": [0, 0, 0]})
    assert c.get(k) == {"final": [0, 0, 0]}
    c.clear()
    assert c.get(k) is None and len(c) == 0


def test_corrupt_entry_is_a_miss(tmp_path):
    c = ResultCache(tmp_path)
    k = c.key(text="x")
    c.put(k, {"a": 1})
    path = next(tmp_path.rglob(f"{k}.json"))
    path.write_text('{"a": ')  # e.g. a disk that filled up under another writer
    assert c.get(k) is None
    path.write_text(json.dumps([1, 2]))
    assert c.get(k) is None


def test_clear_leaves_other_files_alone(tmp_path):
    keep = tmp_path / "README"
    keep.write_text("mine")
    c = ResultCache(tmp_path)
    c.put(c.key(a=1), {"v": 1})
    c.clear()
    assert keep.read_text() == "mine"


def test_bad_key_and_bad_parts_are_refused(tmp_path):
    c = ResultCache(tmp_path)
    with pytest.raises(ValueError):
        c.get("../../etc/passwd")
    with pytest.raises(TypeError):
        c.key(thing=object())


def test_missing_rule_file_is_a_clear_error(tmp_path):
    from marco_asp.errors import MarcoError

    with pytest.raises(MarcoError, match="nothere.lp"):
        ResultCache(tmp_path).key(rules=[tmp_path / "nothere.lp"])


def test_default_cache_honours_environment(tmp_path, monkeypatch):
    monkeypatch.setenv("MARCO_ASP_CACHE", "off")
    assert default_cache() is None
    monkeypatch.setenv("MARCO_ASP_CACHE", str(tmp_path / "c"))
    c = default_cache()
    assert c is not None and c.directory == tmp_path / "c"
    monkeypatch.delenv("MARCO_ASP_CACHE")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert default_cache().directory == tmp_path / "xdg" / "marco-asp"
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert default_cache().directory == tmp_path / "home" / ".cache" / "marco-asp"


def test_editing_a_shipped_module_via_rules_dir_recomputes_only_variants_using_it(tmp_path):
    """The real variants: an edited infer_travel.lp in --rules changes the keys of the
    variants that load it (full, no_implicit_turn) and no others."""
    from marco_asp import ASP_DIR
    from marco_asp.solving.rules import load_variants, module_files

    edited = tmp_path / "rules"
    edited.mkdir()
    (edited / "infer_travel.lp").write_text(
        (ASP_DIR / "infer_travel.lp").read_text() + "\n% edited\n"
    )
    c = ResultCache(tmp_path / "cache")
    m = _tiny_map()
    variants = load_variants()
    changed = set()
    for v in ("full", "no_implicit_travel", "no_implicit_turn", "explicit_only"):
        before = c.run_key(
            text="go to the lamp", map=m, start=(1, 1, 0), mode=None, rule_files=module_files(v)
        )
        after = c.run_key(
            text="go to the lamp",
            map=m,
            start=(1, 1, 0),
            mode=None,
            rule_files=module_files(v, rules_dir=edited),
        )
        if before != after:
            changed.add(v)
    assert changed == {
        v
        for v in ("full", "no_implicit_travel", "no_implicit_turn", "explicit_only")
        if "infer_travel" in variants[v]
    }
    assert changed == {"full", "no_implicit_turn"}


def test_wordnet_on_and_off_give_different_keys(tmp_path, monkeypatch):
    # a text parsed without the WordNet fallback can model an unknown word differently,
    # so its result must not be reused when WordNet is there (and the other way round)
    from marco_asp.language import wordnet

    c = ResultCache(tmp_path / "cache")
    m = _tiny_map()
    files = _variants(tmp_path)["with_travel"]

    def key():
        return c.run_key(
            text="walk to the futon", map=m, start=(1, 1, 0), mode=None, rule_files=files
        )

    monkeypatch.setattr(wordnet, "available", lambda: True)
    on = key()
    monkeypatch.setattr(wordnet, "available", lambda: False)
    off = key()
    assert on != off
    monkeypatch.setattr(wordnet, "available", lambda: True)
    assert key() == on


def test_an_edited_rule_file_is_read_again_for_the_key(tmp_path):
    # rule-file digests are remembered between runs; an edit (new size or time) is seen
    files = _variants(tmp_path)["with_travel"]
    c = ResultCache(tmp_path / "cache")
    m = _tiny_map()
    before = c.run_key(text="turn left", map=m, start=(1, 1, 0), mode=None, rule_files=files)
    files[1].write_text("implicit(travel) :- step(U).\n")  # same size, other content
    import os

    st = os.stat(files[1])
    os.utime(files[1], ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000))
    after = c.run_key(text="turn left", map=m, start=(1, 1, 0), mode=None, rule_files=files)
    assert before != after
