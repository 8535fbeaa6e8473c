"""WordNet fallback and its offline set-up (marco_asp.language.wordnet, .wordnet_setup).

Needs Debian's WordNet 3.0 (``scripts/setup.sh`` installs it); the tests fail with a
pointer to the set-up when it is missing rather than being skipped.
"""

from __future__ import annotations

import gzip
import io
import re
import warnings
from pathlib import Path

import pytest

from marco_asp.language import spelling, wordnet, wordnet_index, wordnet_setup
from marco_asp.language.wordnet import WordNetUnavailableWarning, nearest_concept

# Lexicon words -> concepts, as the SAIL lexicon would have them.
CONCEPTS = {
    **{
        w: w
        for w in """barstool chair easel hatrack lamp sofa blue brick concrete
        flower grass gravel wood yellow butterfly fish tower hall hallway corridor alley
        intersection corner wall end turn go walk face stop""".split()
    },
    "couch": "sofa",
    "stool": "barstool",
    "coat rack": "hatrack",
    "rug": "carpet",
}


@pytest.fixture(scope="module")
def installed():
    wordnet.reset()
    assert wordnet_setup.source_complete(), (
        f"WordNet missing in {wordnet_setup.DEBIAN_WORDNET_DIR}: run scripts/setup.sh"
    )
    assert wordnet.available()
    yield
    wordnet.reset()


@pytest.fixture
def missing(monkeypatch, tmp_path):
    """WordNet as on a machine without it: nothing in nltk's path, no Debian files."""
    monkeypatch.setattr(wordnet, "_nltk_paths", lambda: [str(tmp_path)])
    monkeypatch.setattr(wordnet, "_debian_dir", lambda: tmp_path / "no-wordnet")
    wordnet.reset()
    yield
    wordnet.reset()


# --- nearest concept ---------------------------------------------------------------


@pytest.mark.parametrize(
    "word, concept",
    [
        ("futon", "sofa"),  # the paper's example: futon -> mattress, part of a bed,
        # of which a couch is a kind
        ("couch", "sofa"),  # a lexicon word maps to its concept directly
        ("couches", "sofa"),  # ... in any inflection
        ("loveseat", "sofa"),  # a kind of sofa
        ("armchair", "chair"),
        ("lantern", "lamp"),
        ("steeple", "tower"),
        ("sunflower", "flower"),
        ("bricks", "brick"),
        ("cement", "concrete"),
        ("daisy", "flower"),
        ("moth", "butterfly"),  # a sibling under lepidopteran
        ("wooden", "wood"),  # adjective -> similar adjective -> its noun
        ("grassy", "grass"),
        ("stroll", "walk"),
        ("pivot", "turn"),
        ("halt", "stop"),
    ],
)
def test_nearest_concept(word, concept, installed):
    assert nearest_concept(word, CONCEPTS) == concept


def test_stool_reaches_barstool_both_ways(installed):
    concepts = {"barstool": "barstool", "stool": "barstool", "lamp": "lamp"}
    assert nearest_concept("stool", concepts) == "barstool"
    # WordNet 3.0 has no "barstool"; kinds of stool reach it through "stool".
    assert nearest_concept("footstool", concepts) == "barstool"
    assert nearest_concept("taboret", concepts) == "barstool"
    assert nearest_concept("footstool", {"barstool": "barstool", "lamp": "lamp"}) is None


@pytest.mark.parametrize(
    "word",
    [
        "sky",
        "idea",
        "banana",
        "dog",
        "music",
        "table",
        "window",
        "tree",
        "quickly",
        "xyzzy",
    ],
)
def test_unrelated_words_map_to_nothing(word, installed):
    assert nearest_concept(word, CONCEPTS) is None


def test_equally_near_concepts_give_none(installed):
    # An ottoman is a seat, as a chair, a sofa and a stool are: a coin toss.
    assert nearest_concept("ottoman", CONCEPTS) is None


def test_part_of_speech_hint(installed):
    # Read as a verb "head" leads to going; read as a noun to nothing near.
    assert nearest_concept("head", CONCEPTS, pos="n") is None
    assert nearest_concept("proceed", CONCEPTS, pos="v") == "go"
    assert wordnet.readings("dog") == ["n"]  # its verb sense is rare
    assert wordnet.readings("rose") == ["n"]  # not read as the past of "rise"
    assert wordnet.readings("walked") == ["v"]


def test_results_are_cached(installed):
    concepts = {"couch": "sofa"}
    first = nearest_concept("futon", concepts)
    size = len(wordnet._concept_cache)
    assert nearest_concept("futon", concepts) == first == "sofa"
    assert len(wordnet._concept_cache) == size


def test_known_word_uses_inflections(installed):
    assert wordnet.known_word("hallways") and wordnet.known_word("walked")
    assert wordnet.known_word("easel") and wordnet.known_word("went")  # went: verb.exc
    assert not wordnet.known_word("aesal") and not wordnet.known_word("intesection")
    assert ("hallway", "noun") in wordnet.base_forms("hallways")


# --- without WordNet --------------------------------------------------------------


def test_missing_wordnet_warns_once_and_returns_none(missing):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert wordnet.available() is False
        assert nearest_concept("futon", CONCEPTS) is None
        assert nearest_concept("sky", CONCEPTS) is None
        assert wordnet.known_word("dog") is False
        assert wordnet.reader() is None
        # Spelling repair still works, with only its built-in function words.
        assert spelling.SpellingRepairer({"easel", "the"}).repair("aesal") == "easel"
        assert spelling.SpellingRepairer({"the"}).repair("then") is None
    ours = [w for w in caught if issubclass(w.category, WordNetUnavailableWarning)]
    assert len(ours) == 1
    assert "scripts/setup.sh" in str(ours[0].message)


def test_switched_off_by_environment(monkeypatch):
    monkeypatch.setenv("MARCO_WORDNET", "off")
    wordnet.reset()
    try:
        with pytest.warns(WordNetUnavailableWarning):
            assert not wordnet.available()
    finally:
        monkeypatch.delenv("MARCO_WORDNET")
        wordnet.reset()


def test_falls_back_to_debian_files_via_temp_copy(monkeypatch, installed):
    import nltk

    # A machine where set-up never placed WordNet for nltk: nothing in its data path.
    monkeypatch.setattr(nltk.data, "path", [])
    monkeypatch.setattr(wordnet, "_nltk_paths", lambda: [])
    wordnet.reset()
    try:
        root = wordnet.data_dir()
        assert root is not None and root.name.startswith("marco-wordnet-")
        assert (root / "lexnames").is_file()
        assert wordnet.known_word("futon")
        assert nearest_concept("futon", {"couch": "sofa"}) == "sofa"
    finally:
        wordnet.reset()


def test_unreadable_data_switches_off_without_crash(monkeypatch, tmp_path):
    broken = tmp_path / "corpora" / "wordnet"
    broken.mkdir(parents=True)
    for name in wordnet_setup.REQUIRED_FILES:
        (broken / name).write_text("garbage that is no WordNet index\n")
    (broken / "lexnames").write_text("not a lexnames file\n")
    monkeypatch.setattr(wordnet, "_nltk_paths", lambda: [str(tmp_path)])
    wordnet.reset()
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            assert nearest_concept("futon", CONCEPTS) is None
            assert nearest_concept("futon", {"couch": "sofa"}) is None
        assert sum(issubclass(w.category, WordNetUnavailableWarning) for w in caught) == 1
    finally:
        wordnet.reset()


# --- set-up ----------------------------------------------------------------------


def test_lexnames_match_the_wordnet_documentation():
    lines = wordnet_setup.lexnames_text().splitlines()
    assert len(lines) == 45
    assert lines[0] == "00\tadj.all\t3" and lines[44] == "44\tadj.ppl\t3"
    assert lines[6] == "06\tnoun.artifact\t1" and lines[38] == "38\tverb.motion\t2"
    man = Path("/usr/share/man/man5/lexnames.5WN.gz")
    if man.is_file():  # Debian ships the man page with wordnet-base; compare when there
        documented = re.findall(r"^(\d\d)\t(\S+)", gzip.open(man, "rt").read(), re.M)
        assert [tuple(line.split("\t")[:2]) for line in lines] == documented


def test_lexnames_cover_the_data_files(installed):
    # Every lex_filenum field (the 2nd of a data line) has a name.
    numbers = set()
    for pos in ("noun", "verb", "adj", "adv"):
        with open(wordnet_setup.DEBIAN_WORDNET_DIR / f"data.{pos}", encoding="utf-8") as fp:
            numbers |= {int(line.split()[1]) for line in fp if not line.startswith(" ")}
    assert max(numbers) < len(wordnet_setup.LEXNAMES)


def test_setup_populates_an_nltk_data_dir(monkeypatch, tmp_path, capsys, installed):
    monkeypatch.setenv("NLTK_DATA", str(tmp_path / "data"))
    assert wordnet_setup.main() == 0
    out = capsys.readouterr().out.strip()
    target = tmp_path / "data" / "corpora" / "wordnet"
    assert out.count("\n") == 0 and str(target) in out and "verified" in out
    for name in wordnet_setup.REQUIRED_FILES + ("lexnames",):
        assert (target / name).is_file(), name
    assert not list(target.glob(".*"))  # no temp files left behind
    # Idempotent: a second population writes nothing.
    assert wordnet_setup.populate(wordnet_setup.DEBIAN_WORDNET_DIR, target) == []
    # ... with the compact lemma index, made from the files beside it
    assert wordnet_index.usable(target)
    # And nltk finds it the ordinary way through its data path.
    import nltk

    assert nltk.data.find("corpora/wordnet/lexnames", paths=[str(tmp_path / "data")])


def test_setup_without_debian_files_warns_and_exits_zero(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr(wordnet_setup, "DEBIAN_WORDNET_DIR", tmp_path / "none")
    monkeypatch.setenv("NLTK_DATA", str(tmp_path / "data"))
    assert wordnet_setup.main() == 0
    captured = capsys.readouterr()
    assert "warning" in captured.err and "stays off" in captured.err
    assert captured.err.count("\n") == 1 and captured.out == ""
    assert not (tmp_path / "data").exists()


# --- the README's example: WordNet alone resolves it --------------------------------


def _lexicon_without(tmp_path, word):
    """A copy of the shipped lexicon with ``word`` removed from every phrase list."""
    import yaml

    from marco_asp import LEXICON_DIR
    from marco_asp.language.lexicon import Lexicon

    folder = tmp_path / "lexicon"
    folder.mkdir()
    for path in LEXICON_DIR.glob("*.yaml"):
        docs = list(yaml.safe_load_all(path.read_text(encoding="utf-8")))
        for doc in docs:
            for concept, phrases in (doc or {}).get("concepts", {}).items():
                doc["concepts"][concept] = [p for p in phrases if str(p).lower() != word]
        (folder / path.name).write_text(yaml.safe_dump_all(docs), encoding="utf-8")
    return Lexicon(folder)


@pytest.mark.parametrize("word", ["divan"])
def test_the_readme_wordnet_example_needs_no_lexicon_entry(word, installed, tmp_path):
    # (the README's old example, "futon", reaches sofa only through its lexicon entry:
    # with the entry removed the tagger leaves it unknown)
    from marco_asp.language.lexicon import tag

    lexicon = _lexicon_without(tmp_path, word)
    assert (word,) not in lexicon.phrases
    (_walk, _to, _the, token) = tag(["walk", "to", "the", word], lexicon)
    assert (token.cat, token.concept, token.source) == ("OBJ", "sofa", "wordnet")


def test_divan_is_in_no_lexicon_file():
    from marco_asp import LEXICON_DIR

    assert not any(
        "divan" in p.read_text(encoding="utf-8").lower() for p in LEXICON_DIR.glob("*.yaml")
    )


def test_the_reader_loads_the_same_indexes_as_nltks_own_stream(installed):
    """The lemma indexes and exception lists, read as plain files, are what nltk's
    seekable stream reads (every lemma, part of speech and synset offset)."""
    from nltk.corpus.reader.wordnet import WordNetCorpusReader

    ours = wordnet.reader()
    root = str(wordnet.data_dir())
    cls = wordnet_setup._reader_class()

    class NltkStream(cls):
        def open(self, fileid):
            return WordNetCorpusReader.open(self, fileid)

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        theirs = NltkStream(root, None)
    with ours.open("index.noun") as plain:
        assert isinstance(plain, io.TextIOWrapper)
    assert dict(ours._lemma_pos_offset_map) == dict(theirs._lemma_pos_offset_map)
    assert ours._exception_map == theirs._exception_map
    assert ours.synsets("dog") == theirs.synsets("dog")


# --- the compact lemma index (wordnet_index) ------------------------------------------


@pytest.fixture(scope="module")
def indexed(tmp_path_factory, installed):
    """A WordNet folder with the set-up's lemma index, and nltk's reader of its files."""
    root = tmp_path_factory.mktemp("indexed") / "wordnet"
    wordnet_setup.populate(wordnet_setup.DEBIAN_WORDNET_DIR, root)
    full = wordnet_setup.load_reader(root, use_index=False)
    wordnet_index.write_index(full._lemma_pos_offset_map, root)
    return root, full


def test_the_lemma_index_holds_the_lemma_map_nltk_reads(indexed):
    import random

    root, full = indexed
    index = wordnet_index.open_index(root)
    assert index is not None
    lemmas = full._lemma_pos_offset_map
    assert dict(index.entries()) == dict(lemmas)  # every lemma, pos and offset, in order
    # ... and found by look-up: a sample, the first and last lemmas, words it lacks
    ordered = sorted(lemmas, key=lambda w: w.encode("utf-8"))
    for word in random.Random(0).sample(ordered, 2000) + [ordered[0], ordered[-1]]:
        assert index[word] == lemmas[word] and word in index
    for word in ("", "qqzx", "zzzzzz", "aaaa0", "dog_"):
        assert index[word] == {} and word not in index


def test_the_reader_with_the_index_looks_up_the_same_synsets(indexed):
    root, full = indexed
    fast = wordnet_setup.load_reader(root)
    assert isinstance(fast._lemma_pos_offset_map, wordnet_index.LemmaIndex)
    words = list(CONCEPTS) + [
        "futon",
        "couches",
        "wooden",
        "grassy",
        "ran",
        "rose",
        "bear",
        "divan",
        "taboret",
        "geese",
        "better",
        "lying",
        "qqzx",
    ]
    for word in words:
        for pos in "nvasr":
            assert fast.synsets(word, pos) == full.synsets(word, pos), (word, pos)
    counts = [lemma.count() for lemma in fast.lemmas("dog", "n")]
    assert counts == [lemma.count() for lemma in full.lemmas("dog", "n")]


def test_nearest_concepts_are_the_same_with_the_index(indexed, monkeypatch):
    root, full = indexed
    words = [
        "futon",
        "loveseat",
        "armchair",
        "lantern",
        "steeple",
        "cement",
        "moth",
        "wooden",
        "grassy",
        "stroll",
        "pivot",
        "halt",
        "footstool",
        "divan",
        "sky",
    ]

    def concepts(reader_, index: bool):
        wordnet.reset()
        if index:
            monkeypatch.delenv("MARCO_WORDNET_INDEX", raising=False)
        else:  # the word lists of base_forms read from WordNet's files too
            monkeypatch.setenv("MARCO_WORDNET_INDEX", "off")
        monkeypatch.setattr(wordnet, "_locate", lambda: root)
        monkeypatch.setattr(wordnet, "_reader", reader_)
        return [nearest_concept(w, CONCEPTS) for w in words] + [
            wordnet.base_forms(w) for w in words
        ]

    try:
        assert concepts(wordnet_setup.load_reader(root), True) == concepts(full, False)
    finally:
        wordnet.reset()


def test_an_index_made_from_other_files_is_not_used(indexed, tmp_path):
    root, _ = indexed
    copy = tmp_path / "wordnet"
    wordnet_setup.populate(root, copy)
    (copy / wordnet_index.NAME).write_bytes((root / wordnet_index.NAME).read_bytes())
    assert wordnet_index.open_index(copy) is not None
    with open(copy / "index.adv", "a", encoding="utf-8") as fh:
        fh.write("zzz_extra r 1 0 1 0 00000000\n")  # another WordNet: the index is stale
    assert wordnet_index.open_index(copy) is None
    assert "zzz_extra" in wordnet_setup.load_reader(copy)._lemma_pos_offset_map
