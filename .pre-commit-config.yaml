# pre-commit (in the [dev] extra): `pre-commit install` once, then every commit runs the
# same lint gate as .ci/run (ruff check, ruff format) plus a few file hygiene checks.
# The ruff rev follows the ruff the [test] extra installs; `pre-commit autoupdate` bumps both pins.
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.8
    hooks:
      - id: ruff-check
        args: [--fix]
      - id: ruff-format
  - repo: https://github.com/pre-commit/pre-commit-hooks
    rev: v5.0.0
    hooks:
      - id: trailing-whitespace
      - id: end-of-file-fixer
      - id: check-yaml
      - id: check-toml
