"""The generator-based hardening suite (issue 12): seeded hostile variants of the golden
project through the real ``sv3dvision measure`` (tests/hardening/fuzz.py runs each in a
forked child of one runner, so stdout, stderr and the exit code are the real command's).

Invariants: exit 0, 1 or 2 only; on exit 2 exactly one line on stderr and nothing on stdout;
every stderr line ours, never a traceback; an answer within 30 s; strict JSON with no NaN or
infinity; ``ok`` true exactly on exit 0, and every missing value explained by a problem.

Fast tier: FAST_CASES cases (seed 0) in the normal suite. Long tier: only with ``-m slow``,
SLOW_CASES more with other seeds (``SV3DVISION_FUZZ_SEED`` picks the first one, to hunt for
new cases; keep what they find as tests in test_hostile_projects_cli.py)."""

from __future__ import annotations

import os

import pytest

from .cli_run import cli_env, run_cli
from .fuzz import Case, cases, check_case, run_cases

FAST_CASES = 150
SLOW_CASES = 5000
SLOW_BATCH = 250


def _failures(batch: list[Case], folder) -> list[str]:
    results = run_cases(batch, folder, env=cli_env())
    by_name = {c.name: c for c in batch}
    return [f for f in (check_case(r, by_name[r.name]) for r in results) if f]


def test_the_generator_is_reproducible_and_varied():
    a, b = cases(0, 40), cases(0, 40)
    assert [c.text for c in a] == [c.text for c in b]
    assert [c.text for c in cases(1, 40)] != [c.text for c in a]
    kinds = {w.split(" ")[0] for c in cases(0, FAST_CASES) for w in c.what.split("; ")}
    assert {
        "type",
        "number",
        "literal",
        "nesting",
        "duplicate",
        "unknown",
        "text",
        "huge",
        "drop",
    } <= kinds, kinds


def test_fast_tier_of_hostile_projects_through_the_real_command(tmp_path):
    failures = _failures(cases(0, FAST_CASES), tmp_path)
    assert not failures, f"{len(failures)} of {FAST_CASES} cases broke an invariant:\n" + "\n".join(
        failures[:15]
    )


def test_the_forked_runner_gives_what_the_real_executable_gives(tmp_path):
    # the runner's children are the command line: same exit code, same stderr bytes
    batch = [c for c in cases(0, 30)][:6]
    results = run_cases(batch, tmp_path / "forked", env=cli_env())
    for case, forked in zip(batch, results):
        real = run_cli("measure", "case.json", cwd=tmp_path / "forked" / case.name, timeout=60)
        assert (real.code, real.err) == (forked.code, forked.err), case.what


@pytest.mark.slow
@pytest.mark.parametrize("part", range(SLOW_CASES // SLOW_BATCH))
def test_long_tier_of_hostile_projects(tmp_path, part, request):
    # slow tests run by default in this suite; 5,000 cases (~15 min) only when asked
    if "slow" not in (request.config.getoption("markexpr") or "").replace("not slow", ""):
        pytest.skip("the fuzzer's long tier runs with -m slow")
    seed = int(os.environ.get("SV3DVISION_FUZZ_SEED", "1")) + part
    batch = cases(seed, SLOW_BATCH)
    failures = _failures(batch, tmp_path)
    assert not failures, f"seed {seed}: {len(failures)} of {SLOW_BATCH} cases:\n" + "\n".join(
        failures[:15]
    )
