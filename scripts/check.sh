#!/usr/bin/env bash
# The static checks CI runs before the tests, and .pre-commit-config.yaml runs on commit:
# lint (ruff check), format (ruff format --check) and type hints (mypy, settings and the
# shrinking allow-list in pyproject.toml). Run from anywhere; exits non-zero on a finding.
#
#   scripts/check.sh            # with the python on PATH (or $PYTHON)
#   PYTHON=.venv/bin/python scripts/check.sh
set -uo pipefail
cd "$(dirname "$0")/.."
py=${PYTHON:-python3}
[[ -z ${PYTHON:-} && -x .venv/bin/python ]] && py=.venv/bin/python

status=0
run() {
  echo "check: $*"
  "$py" -m "$@" || status=1
}
run ruff check --output-format concise .
run ruff format --check --output-format concise .
run mypy
exit $status
