# The checks of scripts/check.sh on every commit: `pip install -e ".[dev]"`, then
# `pre-commit install`, and commit with the venv active. The hooks run the ruff and mypy of
# the project's environment (language: system), so their versions and mypy's view of the
# installed packages are those of CI; settings are in pyproject.toml.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: python -m ruff check --force-exclude
        language: system
        types_or: [python, pyi]
      - id: ruff-format
        name: ruff format --check
        entry: python -m ruff format --check --force-exclude
        language: system
        types_or: [python, pyi]
      - id: mypy
        name: mypy
        entry: python -m mypy
        language: system
        types_or: [python, pyi]
        pass_filenames: false
