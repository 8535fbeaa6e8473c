"""Rule modules and variants: which ``asp/*.lp`` files a solve loads.

A *variant* is a named set of modules, listed in ``asp/variants.yaml`` (users edit it).
``--without MODULE`` drops modules from the chosen variant; ``--rules DIR`` points at a
folder of edited modules: a file there named like a shipped module replaces it, and a
``variants.yaml`` there adds or replaces variants (an entry ``full: {base: full, add:
[mine]}`` extends the shipped ``full``).  Any other ``.lp`` file there must be named by
that ``variants.yaml``: a file matching nothing is most often a misspelt module
(``fuzy.lp``), so it is an error naming the nearest module, not a silent new module.
"""

from __future__ import annotations

import difflib
import re
from pathlib import Path

import clingo

from ..errors import MarcoError
from ..io.limits import load_yaml, read_text, trim, why_not
from ..package import ASP_DIR

#: Modules grounded once per map (their atoms become facts for every solve).
STATIC_MODULES = ("world", "perception", "routes")


def _read_variants(path: Path) -> dict:
    data = load_yaml(read_text(path, "variants"), path) or {}
    if not isinstance(data, dict):
        raise MarcoError(f"{path}: want a mapping of variant names")
    for name, entry in data.items():
        where = f"{path}: variant {trim(name)}"
        if not isinstance(name, str):
            raise MarcoError(f"{where}: a variant name must be text")
        if entry is None:
            continue
        if not isinstance(entry, dict):
            raise MarcoError(f"{where}: want modules: [...] or base: NAME")
        for key in ("modules", "add", "without"):
            value = entry.get(key)
            if value is not None and not (
                isinstance(value, list) and all(isinstance(v, str) for v in value)
            ):
                raise MarcoError(
                    f"{where}: {key} must be a list of module names, not {trim(value)}"
                )
        if "base" in entry and not isinstance(entry["base"], str):
            raise MarcoError(f"{where}: base must be a variant name, not {trim(entry['base'])}")
    return data


def load_variants(rules_dir: str | Path | None = None) -> dict[str, list[str]]:
    """Variant name -> ordered module names (file stems)."""
    shipped_file = ASP_DIR / "variants.yaml"
    layers = [(shipped_file, _read_variants(shipped_file))]
    if rules_dir is not None and (Path(rules_dir) / "variants.yaml").exists():
        user_file = Path(rules_dir) / "variants.yaml"
        layers.append((user_file, _read_variants(user_file)))
    names = [n for _, raw in layers for n in raw]
    resolved: dict[tuple[str, int], list[str]] = {}

    def lookup(name: str, below: int) -> int:
        """The top layer under ``below`` defining ``name``."""
        for i in range(min(below, len(layers)) - 1, -1, -1):
            if name in layers[i][1]:
                return i
        raise MarcoError(f"unknown variant '{name}' (known: {', '.join(sorted(set(names)))})")

    def resolve(name: str, layer: int, seen: tuple = ()) -> list[str]:
        if (name, layer) in resolved:
            return resolved[(name, layer)]
        source, raw = layers[layer]
        if (name, layer) in seen:
            raise MarcoError(f"{source}: variant '{name}' derives from itself")
        entry = raw[name] or {}
        if not isinstance(entry, dict):
            raise MarcoError(f"{source}: variant '{name}': want modules: [...] or base: NAME")
        if "modules" in entry:
            modules = list(entry["modules"] or [])
        elif "base" in entry:
            base = str(entry["base"])
            # a user's entry naming its own name as base extends the shipped variant;
            # any other base is the top definition (the user's, where there is one)
            below = layer if base == name else len(layers)
            modules = list(resolve(base, lookup(base, below), seen + ((name, layer),)))
        else:
            raise MarcoError(f"{source}: variant '{name}' has neither modules nor base")
        modules += [m for m in entry.get("add", []) or [] if m not in modules]
        dropped = set(entry.get("without", []) or [])
        resolved[(name, layer)] = [m for m in modules if m not in dropped]
        return resolved[(name, layer)]

    return {name: resolve(name, lookup(name, len(layers))) for name in dict.fromkeys(names)}


def shipped_modules() -> list[str]:
    return sorted(p.stem for p in ASP_DIR.glob("*.lp"))


def module_files(
    variant: str = "full", without=(), rules_dir: str | Path | None = None
) -> list[Path]:
    """The rule files of a variant, in load order, after --without and --rules."""
    variants = load_variants(rules_dir)
    if variant not in variants:
        raise MarcoError(f"unknown variant '{variant}' (known: {', '.join(sorted(variants))})")
    modules = list(variants[variant])
    known = set(shipped_modules())
    if rules_dir is not None:
        rdir = Path(rules_dir)
        if not rdir.is_dir():
            raise MarcoError(f"--rules {rdir}: {why_not(rdir, 'folder')}")
        listed = _all_variant_modules(rules_dir)
        for p in sorted(rdir.glob("*.lp")):
            if p.stem not in known and p.stem not in listed:
                raise MarcoError(unlisted_module_error(p, sorted(known)))
            known.add(p.stem)
    for name in without:
        if name not in known:
            raise MarcoError(
                f"--without {name}: no such module (known: {', '.join(sorted(known))})"
            )
    modules = [m for m in modules if m not in set(without)]
    files = []
    for name in modules:
        path = None
        if rules_dir is not None and (Path(rules_dir) / f"{name}.lp").exists():
            path = Path(rules_dir) / f"{name}.lp"
        elif (ASP_DIR / f"{name}.lp").exists():
            path = ASP_DIR / f"{name}.lp"
        if path is None:
            raise MarcoError(f"variant '{variant}': module '{name}' not found (no {name}.lp)")
        files.append(path)
    return files


def unlisted_module_error(path: Path, modules: list[str]) -> str:
    """One line for a rules-folder file that replaces no module and no variant names."""
    close = difflib.get_close_matches(path.stem, modules, n=1, cutoff=0.6)
    nearest = difflib.get_close_matches(path.stem, modules, n=1, cutoff=0.0)
    hint = (
        f"; did you mean {close[0]}.lp?"
        if close
        else f"; the nearest module is {nearest[0]}.lp"
        if nearest
        else ""
    )
    return (
        f"{path}: matches no rule module and is not listed in "
        f"{path.parent / 'variants.yaml'}{hint} (a new module must be named by a variant"
        f" there, e.g. 'full: {{base: full, add: [{path.stem}]}}')"
    )


def user_modules(files, rules_dir: str | Path | None) -> list[tuple[Path, str]]:
    """(file, what it does) for each loaded module that came from the user's
    ``--rules`` folder: "replaces asp/NAME.lp" or "new module"."""
    if rules_dir is None:
        return []
    rdir = Path(rules_dir).resolve()
    shipped = set(shipped_modules())
    return [
        (Path(f), "replaces the shipped module" if Path(f).stem in shipped else "new module")
        for f in files
        if Path(f).resolve().parent == rdir
    ]


#: a line of prefer.lp naming an optimisation level: "% level 2 penalty: ..."
_LEVEL_LINE = re.compile(r"^\s*(?:%\s*)?level\s+(-?\d+)\s+([A-Za-z_]\w*)\s*:", re.M)


def cost_levels(files) -> dict[int, str]:
    """Optimisation level -> its name, from the "level N NAME:" lines of the loaded
    modules' comments (asp/prefer.lp names its levels so)."""
    levels: dict[int, str] = {}
    for f in files:
        text = Path(f).read_text(encoding="utf-8")
        if "#minimize" in text or "#maximize" in text:
            for m in _LEVEL_LINE.finditer(text):
                levels.setdefault(int(m.group(1)), m.group(2))
    return levels


def named_cost(cost, files) -> list[tuple[str, int]]:
    """clingo's cost vector (highest priority first) as (level name, value) pairs; a
    level no module names is called "level N"; None when the counts do not match."""
    levels = cost_levels(files)
    if not cost:
        return []
    order = sorted(levels, reverse=True)
    if len(order) != len(cost):
        return [(f"level {i}", c) for i, c in zip(range(len(cost) - 1, -1, -1), cost)]
    return [(levels[lv], c) for lv, c in zip(order, cost)]


def cost_text(cost, files) -> str:
    """ "penalty 0, distance 4, turns 1" for clingo's cost [0, 4, 1]."""
    return ", ".join(f"{name} {value}" for name, value in named_cost(cost, files))


def _all_variant_modules(rules_dir) -> set[str]:
    names: set[str] = set()
    for mods in load_variants(rules_dir).values():
        names.update(mods)
    return names


_SCRIPT_RE = re.compile(r"^[ \t]*#script\b", re.MULTILINE)


def rule_text(path: str | Path) -> str:
    """A rule module's text: UTF-8, within the size cap, and plain ASP: a ``#script``
    block would run arbitrary Python or Lua inside the solver, so it is refused."""
    text = read_text(path, "rules")
    m = _SCRIPT_RE.search(_strip_comments(text))
    if m:
        line = text[: m.start()].count("\n") + 1
        raise MarcoError(f"{path}: line {line}: #script blocks are not allowed in rule modules")
    return text


_INCLUDE_RE = re.compile(r'#include\s*"([^"\n]*)"\s*\.')
#: how many files an ``#include`` closure may hold (a loop of includes ends at the first
#: repeat; this bounds a chain of distinct files)
MAX_INCLUDED = 256


def included_files(path: str | Path) -> list[Path]:
    """The files ``path`` brings in by ``#include "FILE".``, and what they include, in
    order of first inclusion (without ``path`` itself).  A name is resolved as clingo
    does: from the current folder first, then beside the including file.  Each is read
    through :func:`rule_text` (size cap, no ``#script``); a missing one is clingo's
    error, said when the file is parsed."""
    found: list[Path] = []
    seen = {Path(path).resolve()}
    todo = [Path(path)]
    while todo:
        current = todo.pop(0)
        text = _strip_comments(rule_text(current))
        for name in _INCLUDE_RE.findall(text):
            target = next((c for c in (Path(name), current.parent / name) if c.is_file()), None)
            if target is None or target.resolve() in seen:
                continue
            if len(found) >= MAX_INCLUDED:
                raise MarcoError(f"{current}: more than {MAX_INCLUDED} files #include'd")
            seen.add(target.resolve())
            found.append(target)
            todo.append(target)
    return found


def rule_closure(files) -> list[Path]:
    """``files`` and every file they ``#include`` (each once, in load order): what a
    solve with them actually reads."""
    out: list[Path] = []
    seen: set[Path] = set()
    for f in files:
        for p in [Path(f), *included_files(f)]:
            if p.resolve() not in seen:
                seen.add(p.resolve())
                out.append(p)
    return out


def _strip_comments(text: str) -> str:
    """The text with %-comments blanked (same length and lines, so offsets still match)."""
    out = re.sub(r"%\*.*?\*%", lambda m: re.sub(r"[^\n]", " ", m.group(0)), text, flags=re.DOTALL)
    return re.sub(r"%[^\n]*", lambda m: " " * len(m.group(0)), out)


def check_syntax(files) -> None:
    """Each rule file parses (without grounding anything): MarcoError ``FILE: line N:
    ...`` for the first error, so a broken ``--rules`` folder stops a command at once."""
    for path in files:
        lines: list[str] = []
        ctl = clingo.Control(
            ["-Wnone"], logger=lambda code, msg: lines.append(msg.strip()), message_limit=5
        )
        try:
            ctl.add("base", [], rule_text(path))
        except RuntimeError:
            first = next((ln for ln in lines if "error" in ln), lines[0] if lines else "")
            first = first.splitlines()[0] if first else "syntax error"
            m = re.match(r"<block>:(\d+):\d+(?:-[\d:]+)?:\s*(.*)", first)
            where = f"line {m.group(1)}: {m.group(2)}" if m else first
            raise MarcoError(f"{path}: {where[:160]}") from None
