"""Packaging glue that pyproject.toml cannot say: the top-level data folders go into the
wheel as ``marco_asp/_data/{asp,lexicon,maps}``.

The checkout keeps ``asp/``, ``lexicon/`` and ``maps/`` at the top, where people edit
them; a wheel must carry them inside the package.  ``package_dir`` maps each folder
onto a data package, and ``marco_asp.package.data_dir`` finds whichever copy is there.
Everything else (name, version, dependencies, entry point) is in pyproject.toml.
"""

from setuptools import find_packages, setup

#: checkout folder -> the files of it that ship
DATA = {"asp": ["*.lp", "*.yaml"], "lexicon": ["*.yaml"], "maps": ["*.yaml", "*.md"]}

setup(
    packages=find_packages(include=["marco_asp", "marco_asp.*"])
    + [f"marco_asp._data.{name}" for name in DATA],
    package_dir={f"marco_asp._data.{name}": name for name in DATA},
    # py.typed: the package's type hints are for its users' type checkers too (PEP 561);
    # marco_asp.web: the page of `marco-asp serve`
    package_data={
        "marco_asp": ["py.typed"],
        **{f"marco_asp._data.{name}": globs for name, globs in DATA.items()},
        "marco_asp.web": ["templates/*.html", "static/*.js", "static/*.css"],
    },
)
