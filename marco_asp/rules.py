"""Rule modules and variants: which ``asp/*.lp`` files a solve loads.

A *variant* is a named set of modules, listed in ``asp/variants.yaml`` (users edit it).
``--without MODULE`` drops modules from the chosen variant; ``--rules DIR`` points at a
folder of edited modules: a file there named like a shipped module replaces it, any
other ``.lp`` file there is added to every variant, and a ``variants.yaml`` there adds
or replaces variants.
"""

from __future__ import annotations

import hashlib
import re
from pathlib import Path

from . import ASP_DIR
from .errors import MarcoError
from .limits import load_yaml, read_text, trim

#: Modules grounded once per map (their atoms become facts for every solve).
STATIC_MODULES = ("world", "perception")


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
            if value is not None and not (isinstance(value, list)
                                          and all(isinstance(v, str) for v in value)):
                raise MarcoError(f"{where}: {key} must be a list of module names,"
                                 f" not {trim(value)}")
        if "base" in entry and not isinstance(entry["base"], str):
            raise MarcoError(f"{where}: base must be a variant name, not {trim(entry['base'])}")
    return data


def load_variants(rules_dir: str | Path | None = None) -> dict[str, list[str]]:
    """Variant name -> ordered module names (file stems)."""
    raw = _read_variants(ASP_DIR / "variants.yaml")
    source = {name: ASP_DIR / "variants.yaml" for name in raw}
    if rules_dir is not None and (Path(rules_dir) / "variants.yaml").exists():
        extra = _read_variants(Path(rules_dir) / "variants.yaml")
        raw.update(extra)
        source.update({name: Path(rules_dir) / "variants.yaml" for name in extra})
    resolved: dict[str, list[str]] = {}

    def resolve(name: str, seen: tuple = ()) -> list[str]:
        if name in resolved:
            return resolved[name]
        if name not in raw:
            raise MarcoError(f"unknown variant '{name}' (known: {', '.join(sorted(raw))})")
        if name in seen:
            raise MarcoError(f"{source[name]}: variant '{name}' derives from itself")
        entry = raw[name] or {}
        if not isinstance(entry, dict):
            raise MarcoError(f"{source[name]}: variant '{name}': want modules: [...] or base: NAME")
        if "modules" in entry:
            modules = list(entry["modules"] or [])
        elif "base" in entry:
            modules = list(resolve(str(entry["base"]), seen + (name,)))
        else:
            raise MarcoError(f"{source[name]}: variant '{name}' has neither modules nor base")
        modules += [m for m in entry.get("add", []) or [] if m not in modules]
        dropped = set(entry.get("without", []) or [])
        resolved[name] = [m for m in modules if m not in dropped]
        return resolved[name]

    for name in raw:
        resolve(name)
    return resolved


def shipped_modules() -> list[str]:
    return sorted(p.stem for p in ASP_DIR.glob("*.lp"))


def module_files(variant: str = "full", without=(), rules_dir: str | Path | None = None) -> list[Path]:
    """The rule files of a variant, in load order, after --without and --rules."""
    variants = load_variants(rules_dir)
    if variant not in variants:
        raise MarcoError(f"unknown variant '{variant}' (known: {', '.join(sorted(variants))})")
    modules = list(variants[variant])
    known = set(shipped_modules())
    extra_files: list[Path] = []
    if rules_dir is not None:
        rdir = Path(rules_dir)
        if not rdir.is_dir():
            raise MarcoError(f"--rules {rdir}: not a folder")
        for p in sorted(rdir.glob("*.lp")):
            known.add(p.stem)
            if p.stem not in modules and p.stem not in _all_variant_modules(rules_dir):
                extra_files.append(p)
    for name in without:
        if name not in known:
            raise MarcoError(f"--without {name}: no such module (known: {', '.join(sorted(known))})")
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
    return files + [p for p in extra_files if p.stem not in set(without)]


def _all_variant_modules(rules_dir) -> set[str]:
    names: set[str] = set()
    for mods in load_variants(rules_dir).values():
        names.update(mods)
    return names


def content_hash(files) -> str:
    """A digest of the rule files' names and contents (for caching results)."""
    h = hashlib.sha256()
    for p in files:
        h.update(Path(p).name.encode())
        h.update(b"\0")
        h.update(Path(p).read_bytes())
        h.update(b"\0")
    return h.hexdigest()


_SCRIPT_RE = re.compile(r"^[ \t]*#script\b", re.MULTILINE)


def rule_text(path: str | Path) -> str:
    """A rule module's text: UTF-8, within the size cap, and plain ASP: a ``#script``
    block would run arbitrary Python or Lua inside the solver, so it is refused."""
    text = read_text(path, "rules")
    m = _SCRIPT_RE.search(_strip_comments(text))
    if m:
        line = text[:m.start()].count("\n") + 1
        raise MarcoError(f"{path}: line {line}: #script blocks are not allowed in rule modules")
    return text


def _strip_comments(text: str) -> str:
    """The text with %-comments blanked (same length and lines, so offsets still match)."""
    out = re.sub(r"%\*.*?\*%", lambda m: re.sub(r"[^\n]", " ", m.group(0)), text, flags=re.DOTALL)
    return re.sub(r"%[^\n]*", lambda m: " " * len(m.group(0)), out)
