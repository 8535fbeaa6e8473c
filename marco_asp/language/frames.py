"""Content frames: a sentence's chunk tree -> clauses as nested attribute-value dicts.

A clause frame keeps what matters for the route and drops word order, inflection and
spelling: ``{"verb": "go", "dirs": [...], "times": 2, "args": [{"prep": "until",
"np": {...}}], "be": False, ...}``.  A noun-phrase frame is ``{"head": "intersection",
"headcat": "PLACE", "floors": ["brick"], "objs": [], "pics": [], "ord": 2, "num": None,
"where": "left", "with": [np...], "neg": False}``.  Constituents that no slot takes are
listed in ``frame["dropped"]``.
"""

from __future__ import annotations

from .grammar import chunk
from .lexicon import Token

#: verbs that report arriving or seeing inside a condition ("until you reach X")
_SUBORDINATE_VERBS = {"reach", "search", "see", "go", "face", "turn", "take"}
#: condition words that open a subordinate clause with its own (ignored) verb
_CLAUSE_PREPS = {"until", "when", "at", "so", "after", "before", "past", "to"}
_STARTERS = {"VERB", "BE", "DECL", "POSN"}


def _np_frame(tokens: list[Token]) -> dict:
    f = {"kind": "np", "head": None, "headcat": None, "floors": [], "objs": [], "pics": [],
         "ord": None, "num": None, "where": None, "with": [], "neg": False, "pos": None,
         "words": " ".join(t.word for t in tokens)}
    for t in tokens:
        if t.cat == "FLOOR":
            f["floors"].append(t.concept)
        elif t.cat == "OBJ":
            f["objs"].append(t.concept)
        elif t.cat == "PIC":
            f["pics"].append(t.concept)
        elif t.cat == "ORD":
            f["ord"] = int(t.concept)
        elif t.cat == "NUM":
            f["num"] = int(t.concept)
        elif t.cat == "NEG":
            f["neg"] = True
        if t.cat in ("FLOORN", "PATH", "PLACE", "OBJ", "PICN", "UNIT", "POSN", "FLOOR", "PIC"):
            f["head"], f["headcat"] = t.concept, t.cat
    if f["headcat"] == "POSN":
        f["pos"] = f["num"] if f["num"] is not None else f["ord"]
    # "black easel": a colour word before an object describes the object, not a floor
    if f["objs"] and f["headcat"] == "OBJ" and f["floors"]:
        f["floors"] = []
    return f


def _flatten(tree, tokens: list[Token]) -> list[dict]:
    """Top-level constituents in order: NP / DIRP / PP nodes and single tags."""
    out = []

    def toks(node):
        return [tokens[int(i)] for i, _ in node.leaves()]

    for node in tree:
        if hasattr(node, "label"):
            label = node.label()
            if label == "VP":
                out.extend(_flatten(node, tokens))
            elif label == "NP":
                out.append(_np_frame(toks(node)))
            elif label == "DIRP":
                ts = toks(node)
                d = {"kind": "dirp", "dir": ts[-1].concept, "ord": None, "num": None,
                     "words": " ".join(t.word for t in ts)}
                for t in ts:
                    if t.cat == "ORD":
                        d["ord"] = int(t.concept)
                    elif t.cat == "NUM":
                        d["num"] = int(t.concept)
                out.append(d)
            elif label == "PP":
                preps = [t.concept for t in toks(node) if t.cat == "PREP"]
                for child in node:
                    if hasattr(child, "label"):
                        inner = _flatten(type(node)("S", [child]), tokens)
                        obj = inner[0] if inner else None
                    else:
                        t = tokens[int(child[0])]
                        if t.cat in ("PREP", "DET"):
                            continue
                        obj = {"kind": "side", "where": t.concept, "words": t.word} if t.cat == "SIDE" \
                            else {"kind": "tok", "cat": t.cat, "concept": t.concept, "words": t.word}
                    out.append({"kind": "pp", "preps": preps, "obj": obj,
                                "words": " ".join(t.word for t in toks(node))})
            else:
                out.extend(_flatten(node, tokens))
        else:
            t = tokens[int(node[0])]
            out.append({"kind": "tok", "cat": t.cat, "concept": t.concept, "words": t.word})
    return out


def _is(c: dict, cat: str, concept: str | None = None) -> bool:
    return c["kind"] == "tok" and c["cat"] == cat and (concept is None or c["concept"] == concept)


def _starts_clause(items: list[dict], j: int) -> bool:
    if j >= len(items):
        return False
    c = items[j]
    if c["kind"] == "tok" and c["cat"] in _STARTERS:
        return True
    if c["kind"] == "tok" and c["cat"] == "PRON" and c["concept"] == "you":
        return True
    if c["kind"] == "dirp" and c["dir"] != "back" and (j + 1 >= len(items) or not (items[j + 1]["kind"] == "tok" and items[j + 1]["cat"] == "CONJ")):
        return True
    if c["kind"] == "tok" and c["cat"] in ("DET", "PRON") and j + 1 < len(items) and items[j + 1]["kind"] == "tok" and items[j + 1]["cat"] == "BE":
        return True
    if c["kind"] == "tok" and c["cat"] == "PREP" and c["concept"] in ("when", "at"):
        return True
    if c["kind"] == "pp" and c["preps"] and c["preps"][0] in ("at", "when", "backto"):
        return True
    if c["kind"] == "np" and c["headcat"] == "POSN":
        return True
    return False


def _split(items: list[dict]) -> list[list[dict]]:
    """Split constituents into clauses at separators that start a new clause, and at a
    second main verb."""
    clauses, cur = [], []
    has_verb = False
    subordinate = False
    for j, c in enumerate(items):
        sep = c["kind"] == "tok" and c["cat"] in ("COMMA", "CONJ")
        if sep:
            side_pair = (c["concept"] != "then" and j > 0 and items[j - 1]["kind"] == "pp"
                         and (items[j - 1].get("obj") or {}).get("kind") == "side"
                         and j + 1 < len(items) and items[j + 1]["kind"] == "dirp")
            if side_pair:
                cur.append(c)   # "to your left and right (should be ...)": one place, two sides
                continue
            if c["concept"] == "then" or _starts_clause(items, j + 1):
                if cur:
                    clauses.append(cur)
                cur, has_verb, subordinate = [], False, False
                continue
            cur.append(c)
            continue
        if c["kind"] == "tok" and c["cat"] == "PREP" and c["concept"] in _CLAUSE_PREPS:
            subordinate = True
        if c["kind"] == "pp" and c["preps"] and c["preps"][-1] in ("until", "when", "so"):
            subordinate = True
        if c["kind"] == "tok" and c["cat"] == "VERB":
            if has_verb and not subordinate and cur:
                clauses.append(cur)
                cur, subordinate = [], False
            if not subordinate:
                has_verb = True
        cur.append(c)
    if cur:
        clauses.append(cur)
    return clauses


def _clause_frame(items: list[dict]) -> dict:
    f = {"verb": None, "verb_word": None, "dirs": [], "times": None, "args": [],
         "be": False, "you": False, "neg": False, "decl": False, "tee": False,
         "end": False, "pos": None, "dropped": [], "words": " ".join(c["words"] for c in items)}
    prep = None          # a condition word waiting for its object
    last_np = None
    last_with = None     # the noun phrase just attached with "with/containing/of", if any
    for c in items:
        k = c["kind"]
        prev_with, last_with = last_with, None
        if k == "tok" and c["cat"] in ("DET", "FILL", "MOD"):
            last_with = prev_with   # words that do not end the phrase
        if k == "tok":
            cat, concept = c["cat"], c["concept"]
            if cat == "VERB":
                if prep is not None or (f["verb"] is not None):
                    # "until you reach X", "when you see X": the verb belongs to the condition
                    if prep is None:
                        f["dropped"].append(c["words"])
                    continue
                f["verb"], f["verb_word"] = concept, c["words"]
            elif cat == "PREP":
                prep = concept
            elif cat == "BE":
                f["be"] = True
            elif cat == "PRON":
                if concept == "you":
                    f["you"] = True
                elif prep is not None:
                    f["args"].append({"prep": prep, "np": {"kind": "pron", "words": c["words"]}})
                    prep = None
                elif f["verb"] is not None and not f["args"] and not f["be"] and c["words"] != "here":
                    # "take it", "go there": the verb's object refers back (resolved by
                    # the modeler to the last thing mentioned)
                    f["args"].append({"prep": None, "np": {"kind": "pron", "words": c["words"]}})
            elif cat == "NEG":
                f["neg"] = True
            elif cat == "DECL":
                f["decl"] = True
            elif cat == "TEEPHRASE":
                f["args"].append({"prep": prep, "np": _tee_np()})
                prep = None
            elif cat == "ENDPHRASE":
                f["end"] = True
            elif cat == "TIMES":
                f["times"] = int(concept)
            elif cat == "NUM":
                if prep is None and f["pos"] is None and f["args"] and f["args"][-1]["np"].get("headcat") == "POSN":
                    f["args"][-1]["np"]["pos"] = int(concept)
                elif prep is None and f["verb"] is None:
                    f["bare_num"] = int(concept)   # "the end of this hall is 5", "3 is at ..."
                    f["num_first"] = c is items[0]
                else:
                    f["dropped"].append(c["words"])
            elif cat in ("DET", "FILL", "MOD", "CONJ", "COMMA"):
                pass
            else:
                f["dropped"].append(c["words"])
        elif k == "np":
            if c["headcat"] == "POSN":
                f["pos"] = c["pos"] if c["pos"] is not None else f["pos"]
                f["decl"] = True
                continue
            if prep in ("with", "of") and last_np is not None:
                last_np["with"].append(c)
                prep, last_with = None, c
                continue
            if prep is None and last_np is not None and f["args"] and f["args"][-1]["np"] is last_np \
                    and items and _coordinated(items, c):
                last_np["with"].append(c)
                continue
            f["args"].append({"prep": prep, "np": c})
            last_np, prep = c, None
        elif k == "dirp":
            if c["dir"] == "back" and last_np is not None and last_np.get("where"):
                last_np.setdefault("also", []).append("back")  # "the wall on your right and back"
                continue
            if prep is not None and prep not in ("to", "toward", "onto", "into"):
                f["args"].append({"prep": prep, "np": c})
                prep = None
            else:
                f["dirs"].append(c)
                prep = None
        elif k == "side":
            pass
        elif k == "pp":
            obj = c["obj"]
            p = c["preps"][-1] if c["preps"] else prep
            if obj is None:
                continue
            if obj["kind"] == "side":
                target = last_np
                if obj["where"] == "back" and prev_with is not None and prev_with.get("where") is None:
                    # "the hall with the end containing the easel at your back": what is
                    # behind is the thing just described, not the hall
                    target = prev_with
                if target is not None and target.get("where") is None:
                    target["where"] = obj["where"]
                elif obj["where"] in ("left", "right"):
                    # "side": said as a place ("to your left is ..."), not a direction word
                    f["dirs"].append({"kind": "dirp", "dir": obj["where"], "ord": None, "num": None,
                                      "words": c["words"], "side": True})
                else:
                    f["dropped"].append(c["words"])
                continue
            if obj["kind"] == "np" and obj["headcat"] == "POSN":
                f["decl"], f["pos"] = True, obj["pos"] if obj["pos"] is not None else f["pos"]
                continue
            if obj["kind"] == "tok" and obj["cat"] == "NUM" and p == "at":
                f["pos_at"] = int(obj["concept"])   # "you are at 6": a named position
                continue
            if obj["kind"] == "np" and p in ("with", "of") and last_np is not None:
                last_np["with"].append(obj)
                last_with = obj
                continue
            if obj["kind"] == "np" and p == "at" and prev_with is not None \
                    and obj["headcat"] == "PLACE" and obj["head"] == "end":
                # "the black hallway with the easel at the end of it": where the easel
                # stands along the hall, not a place to go to first
                prev_with["with"].append(obj)
                last_with = prev_with
                continue
            if p == "when" and c["words"].split()[0] == "where" and obj["kind"] == "np" \
                    and (f["end"] or any(a["prep"] in ("to", "until", "into") for a in f["args"])):
                # "all the way to the end of the hall where the green and yellow paths
                # meet": the where-clause describes the goal just named
                p = "to"
            if obj["kind"] == "dirp" and p in ("to", "toward", "onto", "into"):
                f["dirs"].append(obj)
                continue
            if obj["kind"] == "tok":
                if obj["cat"] == "PRON" and obj["concept"] == "you":
                    prep = p  # "until you ...": the condition's object follows
                    continue
                obj = {"kind": "pron", "words": obj["words"]} if obj["cat"] == "PRON" else obj
                if obj["kind"] == "tok":
                    f["dropped"].append(c["words"])
                    continue
            f["args"].append({"prep": p, "np": obj})
            if obj["kind"] == "np":
                last_np = obj
            prep = None
    if f.get("bare_num") is not None and (f["be"] or f.get("num_first")) and f["pos"] is None and not f["decl"]:
        f["decl"], f["pos"] = True, f["bare_num"]   # a bare number beside "is": a position
    if f.get("pos_at") is not None and f["verb"] is None:
        f["decl"], f["pos"] = True, f["pos_at"]
    if prep is not None and not f["args"]:
        f["dangling"] = prep
    return f


def _coordinated(items: list[dict], c: dict) -> bool:
    """Whether NP ``c`` follows "and"/"or" directly (a coordinated noun phrase)."""
    for j, x in enumerate(items):
        if x is c:
            return j > 0 and items[j - 1]["kind"] == "tok" and items[j - 1]["cat"] == "CONJ"
    return False


def _tee_np() -> dict:
    f = _np_frame([])
    f.update(head="tee", headcat="PLACE", words="only left or right")
    return f


def build_frames(tokens: list[Token]) -> list[dict]:
    """Clause frames of one tagged sentence, in order."""
    items = _flatten(chunk(tokens), tokens)
    return [_clause_frame(cl) for cl in _split(items)]
