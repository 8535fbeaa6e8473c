"""The result cache trusts nothing on disk (issue 23, defects 2-4): links are never
followed, folders are private, an entry is used only when it meets the stored run's
schema (anything else is a miss and is rewritten), and the key covers every input
that changes a result (the WordNet data read, #include'd rule files, the clingo
version, the solving code).

The map of the runs (the corpus: "turn left" and "turn right", from (0,0) facing 90;
two runs, so that they are followed as a group, as a real evaluation's are):

    (0,0) --blue-- (1,0)        position 1 at (0,0), a lamp at (1,0)
"""

from __future__ import annotations

import json
import shutil
import stat
from pathlib import Path

import pytest

from marco_asp import ASP_DIR
from marco_asp.cli import main
from tiny_corpus import TINY_YAML

#: two sentences on the tiny map (tests/tiny_corpus.py), so that a store meets an entry
CORPUS = (
    '<examples><example id="1-1" map="tiny"><instruction>turn left</instruction>'
    "<path>[(0, 0, 90), (0, 0, 0)]</path></example>"
    '<example id="1-2" map="tiny"><instruction>turn right</instruction>'
    "<path>[(0, 0, 90), (0, 0, 180)]</path></example></examples>\n"
)


@pytest.fixture
def tiny(tmp_path, monkeypatch):
    (tmp_path / "tiny.yaml").write_text(TINY_YAML, encoding="utf-8")
    corpus = tmp_path / "SingleSentence.tiny.xml"
    corpus.write_text(CORPUS, encoding="utf-8")
    cache = tmp_path / "cache"
    monkeypatch.setenv("MARCO_ASP_CACHE", str(cache))
    return tmp_path, corpus, cache


def _evaluate(folder: Path, corpus: Path, *extra) -> tuple[int, dict]:
    out = folder / "r.json"
    out.unlink(missing_ok=True)
    argv = ["evaluate", str(corpus), "--maps", str(folder), "--jobs", "1", "--json", str(out)]
    rc = main(argv + list(extra))
    return rc, json.loads(out.read_text(encoding="utf-8")) if out.exists() else {}


def _success(report: dict) -> float:
    return next(r["success"] for r in report["summary"] if r["map"] == "all")


def _entries(cache: Path) -> list[Path]:
    return sorted(cache.glob("??/*.json"))


# -- 2: links ----------------------------------------------------------------------------


def test_an_entry_replaced_by_a_symlink_leaves_the_decoy_unchanged(tiny):
    folder, corpus, cache = tiny
    rc, first = _evaluate(folder, corpus)
    assert rc == 0 and _success(first) == 1.0
    decoy = folder / "decoy.txt"
    decoy.write_text("precious\n", encoding="utf-8")
    entry = _entries(cache)[0]
    entry.unlink()
    entry.symlink_to(decoy)
    rc, again = _evaluate(folder, corpus)
    assert rc == 0 and _success(again) == 1.0  # the uncached result
    assert decoy.read_text(encoding="utf-8") == "precious\n"
    assert not entry.is_symlink() and _value(entry)["final"]


def test_a_symlinked_subfolder_puts_nothing_outside_the_cache(tiny):
    folder, corpus, cache = tiny
    _evaluate(folder, corpus)
    outside = folder / "outside"
    outside.mkdir()
    for sub in {e.parent for e in _entries(cache)}:
        shutil.rmtree(sub)
        sub.symlink_to(outside, target_is_directory=True)
    rc, report = _evaluate(folder, corpus)
    assert rc == 0 and _success(report) == 1.0
    assert list(outside.iterdir()) == []


def test_cache_folders_are_private_to_the_user(tiny):
    folder, corpus, cache = tiny
    _evaluate(folder, corpus)
    for d in [cache, *(e.parent for e in _entries(cache))]:
        assert stat.S_IMODE(d.stat().st_mode) & 0o077 == 0, oct(d.stat().st_mode)


# -- 3: well-formed but wrong entries ----------------------------------------------------


def _value(entry: Path) -> dict:
    return json.loads(entry.read_text(encoding="utf-8"))["value"]


def _rewrite(entry: Path, change) -> None:
    """Change an entry's value and seal it again (as a writer who knows the format
    would): the schema alone must catch it."""
    from marco_asp.followers.cache import seal

    data = _value(entry)
    change(data)
    entry.write_text(json.dumps(seal(entry.stem, data)), encoding="utf-8")


@pytest.mark.parametrize(
    "change",
    [
        lambda d: d["details"].update(ground_ms="many"),  # a string where a number belongs
        lambda d: d.update(final=[0, 0, 45]),  # no heading
        lambda d: d["actions"].append({"action": "left"}),  # an action without its pose
        lambda d: d.update(extra=1),
    ],
    ids=["string-for-number", "bad-heading", "short-action", "unknown-key"],
)
def test_an_entry_that_breaks_the_schema_is_a_miss_and_is_rewritten(tiny, change):
    folder, corpus, cache = tiny
    _evaluate(folder, corpus)
    entries = _entries(cache)

    def walk(e: Path) -> tuple:
        d = _value(e)
        return d["final"], d["actions"], sorted(d), sorted(d["details"])

    good = [walk(e) for e in entries]
    for e in entries:
        _rewrite(e, change)
    rc, report = _evaluate(folder, corpus)
    assert rc == 0 and _success(report) == 1.0
    assert all(r["error"] is None for it in report["items"] for r in it["runs"])
    assert [walk(e) for e in entries] == good  # rewritten whole


def test_the_stored_schema_refuses_a_string_where_a_number_belongs(tiny):
    """Timings are summed per group of runs (experiments/runs.py): a string there was
    a ValueError traceback."""
    from marco_asp.followers.asp import outcome_from_dict

    folder, corpus, cache = tiny
    _evaluate(folder, corpus)
    entry = _value(_entries(cache)[0])
    assert outcome_from_dict(entry).final.heading in (0, 180)
    for key in ("ground_ms", "solve_ms", "replay_ms", "parse_ms"):
        bad = json.loads(json.dumps(entry))
        bad["details"][key] = "many"
        with pytest.raises(ValueError):
            outcome_from_dict(bad)


def test_a_deeply_nested_entry_is_a_miss_not_a_crash(tiny):
    folder, corpus, cache = tiny
    _evaluate(folder, corpus)
    for e in _entries(cache):
        e.write_text("[" * 100_000 + "]" * 100_000, encoding="utf-8")
    rc, report = _evaluate(folder, corpus)
    assert rc == 0 and _success(report) == 1.0


# -- 4: the key covers what changes a result ----------------------------------------------


def _key(**change):
    from marco_asp.followers.cache import ResultCache
    from marco_asp.world.maps import parse_yaml_map

    m = parse_yaml_map(TINY_YAML, "tiny.yaml")
    parts = dict(text="turn left", map=m, start=(0, 0, 90), mode=None, rule_files=[])
    return ResultCache("unused").run_key(**{**parts, **change})


def test_another_wordnet_copy_gives_another_key(tmp_path, monkeypatch):
    from marco_asp.language import wordnet

    real = wordnet.data_dir()
    if real is None:
        pytest.skip("WordNet is not installed here")
    before = _key()
    copy = tmp_path / "corpora" / "wordnet"
    copy.mkdir(parents=True)
    for f in real.iterdir():
        (copy / f.name).symlink_to(f)
    (copy / "index.noun").unlink()  # the copy lacks a word
    lines = (real / "index.noun").read_text(encoding="utf-8").splitlines(keepends=True)
    (copy / "index.noun").write_text(
        "".join(ln for ln in lines if not ln.startswith("futon ")), encoding="utf-8"
    )
    monkeypatch.setattr(wordnet, "_nltk_paths", lambda: [str(tmp_path)])
    wordnet.reset()
    try:
        assert wordnet.data_dir() == copy
        assert _key() != before
    finally:
        monkeypatch.undo()
        wordnet.reset()
    assert _key() == before


def test_another_clingo_version_gives_another_key(monkeypatch):
    import clingo

    before = _key()
    monkeypatch.setattr(clingo, "__version__", "0.0.1")
    assert _key() != before


def test_a_changed_solving_module_gives_another_engine_digest(tmp_path):
    from marco_asp.followers.cache import ENGINE_GLOBS, tree_digest
    from marco_asp.package import PACKAGE_DIR

    root = tmp_path / "root"
    shutil.copytree(PACKAGE_DIR, root / "marco_asp", ignore=shutil.ignore_patterns("__pycache__"))
    before = tree_digest(ENGINE_GLOBS, root)
    for name in ("windows.py", "batch.py"):
        path = root / "marco_asp" / "solving" / name
        path.write_text(path.read_text(encoding="utf-8") + "\n# changed\n", encoding="utf-8")
        after = tree_digest(ENGINE_GLOBS, root)
        assert after != before, name
        before = after


def test_a_changed_included_rule_file_is_not_served_from_the_cache(tiny):
    folder, corpus, cache = tiny
    rules = folder / "rules"
    rules.mkdir()
    extra = folder / "extra.lp"
    extra.write_text("% nothing yet\n", encoding="utf-8")
    (rules / "prefer.lp").write_text(
        (ASP_DIR / "prefer.lp").read_text(encoding="utf-8") + f'\n#include "{extra}".\n',
        encoding="utf-8",
    )
    rc, first = _evaluate(folder, corpus, "--rules", str(rules))
    assert rc == 0 and _success(first) == 1.0
    extra.write_text(":- sentence(1).\n", encoding="utf-8")  # now nothing can be planned
    rc, again = _evaluate(folder, corpus, "--rules", str(rules))
    assert _success(again) == 0.0
    assert all(r["error"] for it in again["items"] for r in it["runs"])


def test_an_entry_changed_by_a_byte_or_moved_to_another_key_is_a_miss(tmp_path):
    from marco_asp.followers.cache import ResultCache

    cache = ResultCache(tmp_path / "c")
    a, b = "a" * 64, "b" * 64
    cache.put(a, {"n": 1, "text": "turn left"})
    assert cache.get(a) == {"n": 1, "text": "turn left"}
    path = tmp_path / "c" / "aa" / f"{a}.json"
    sealed = path.read_bytes()
    path.write_bytes(sealed.replace(b'"n":1', b'"n":2'))
    assert cache.get(a) is None
    (tmp_path / "c" / "bb").mkdir(mode=0o700)
    (tmp_path / "c" / "bb" / f"{b}.json").write_bytes(sealed)
    assert cache.get(b) is None
