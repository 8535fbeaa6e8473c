"""What a run's JSON records about how it was made, so a figure can be traced back:
the package version, the git commit of the checkout (when it is one), the variant and
the rule modules loaded with their digests, the mode, the time limit and clingo options.
"""

from __future__ import annotations

import functools
import subprocess
from pathlib import Path

from .cache import file_digest  # the cache key's digest: each file read once
from .package import PROJECT_ROOT, __version__
from .solving.rules import user_modules


@functools.lru_cache(maxsize=1)
def git_commit() -> dict | None:
    """{"commit": sha, "dirty": bool} of the checkout the package runs from; None for an
    installed wheel (no .git beside the package) or when git is not at hand."""
    if not (PROJECT_ROOT / ".git").exists():
        return None
    try:
        sha = subprocess.run(["git", "-C", str(PROJECT_ROOT), "rev-parse", "HEAD"],
                             capture_output=True, text=True, timeout=10)
        if sha.returncode != 0:
            return None
        status = subprocess.run(["git", "-C", str(PROJECT_ROOT), "status", "--porcelain",
                                 "--untracked-files=no"], capture_output=True, text=True,
                                timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    return {"commit": sha.stdout.strip(), "dirty": bool(status.stdout.strip())}


def _cache_in_use(options: dict) -> str:
    """Where results were cached: a folder, or why not at all."""
    if options.get("cache", True) is False:
        return "off (--no-cache)"
    from .cache import default_cache

    cache = default_cache()
    return str(cache.directory) if cache is not None else "off (MARCO_ASP_CACHE)"


def run_record(follower: str = "asp", options: dict | None = None) -> dict:
    """The provenance of a run of ``follower`` with its command-line ``options``
    (variant, without, rules, mode, time_limit, clingo_args)."""
    options = dict(options or {})
    git = git_commit()
    record = {"version": __version__,
              "git_commit": git["commit"] if git else None,
              "git_dirty": git["dirty"] if git else None,
              "follower": follower}
    if follower == "asp":
        from .solving.rules import module_files

        variant = options.get("variant") or "full"
        files = module_files(variant, tuple(options.get("without") or ()), options.get("rules"))
        front_end = options.get("front_end") or "grammar"
        if front_end != "grammar":  # the taggers bring their decoding module
            from .package import ASP_DIR

            files.append(ASP_DIR / "crf_decode.lp")
        record.update({
            "variant": variant,
            "without": list(options.get("without") or []),
            "rules": options.get("rules"),
            "modules": module_records(files, options.get("rules")),
            "mode": options.get("mode") or "joint",
            "time_limit": float(options.get("time_limit") or 10.0),
            "clingo_args": list(options.get("clingo_args") or []),
            "cache": _cache_in_use(options),
            "front_end": front_end,
            "crf_model": options.get("crf_model"),
        })
    return record


def module_records(files, rules_dir: str | Path | None = None) -> list[dict]:
    """What a run's JSON says about its rule modules: name, file, sha256, origin."""
    mine = {Path(f) for f, _ in user_modules(files, rules_dir)}
    return [{"module": Path(f).stem, "file": str(f),
             "sha256": file_digest(f),
             "from": "rules folder" if Path(f) in mine else "shipped"} for f in files]
