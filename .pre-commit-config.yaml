# pre-commit (https://pre-commit.com): after `pip install pre-commit && pre-commit install`
# these run before every commit, as .ci/run runs them.  The hooks are local: they use
# the ruff and mypy of the test extra (pip install -e '.[test]'), the versions CI uses.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff check (pyproject.toml [tool.ruff.lint])
        entry: ruff check --force-exclude
        language: system
        types: [python]
      - id: ruff-format
        name: ruff format --check
        entry: ruff format --check --force-exclude
        language: system
        types: [python]
      - id: mypy
        name: mypy (the public API and marco_asp/solving, pyproject.toml [tool.mypy])
        entry: mypy
        language: system
        types: [python]
        pass_filenames: false
