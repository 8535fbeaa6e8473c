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
      # TODO(issue 21): enable after the code base has been run through `ruff format`
      # once (the lead does it after merging the branches):
      # - id: ruff-format
      #   name: ruff format --check
      #   entry: ruff format --check --force-exclude
      #   language: system
      #   types: [python]
      - id: mypy
        name: mypy (the public API and marco_asp/solving, pyproject.toml [tool.mypy])
        entry: mypy
        language: system
        types: [python]
        pass_filenames: false
