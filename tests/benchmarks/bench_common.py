"""What the dataset benchmarks share (bench_yud.py, bench_ecd.py, bench_lu_ratio.py): the
area under a cumulative error curve, the two fixed halves of a dataset, and the command-line
options for choosing a constant on half A (``--half``, ``--param``, ``--const``).

Not collected by pytest (tests/benchmarks is excluded); imported by the scripts beside it.
"""

from __future__ import annotations

import argparse
import importlib

import numpy as np

from sv3dvision.core.auto import AutoParams


def auc(errors, limit):
    """Area under the cumulative error curve on [0, limit], normalised to 1 (in %): the
    sorted errors (capped at ``limit``; an infinite one never counts) as a recall curve."""
    e = np.sort(np.minimum(np.asarray(errors, float), limit))
    n = len(e)
    xs = np.concatenate([[0.0], e, [limit]])
    ys = np.concatenate([[0.0], np.arange(1, n + 1) / n, [1.0]])
    area = np.sum(np.diff(xs) * ys[:-1])
    return 100.0 * area / limit


def halves(names):
    """The two fixed halves (A, B) of a name list: sorted, even and odd positions."""
    names = sorted(names)
    return names[0::2], names[1::2]


def set_constants(settings):
    """``MODULE.NAME=VALUE`` -> sv3dvision.core.MODULE.NAME = eval(VALUE) (benchmark only)."""
    for kv in settings:
        name, value = kv.split("=", 1)
        mod, attr = name.rsplit(".", 1)
        m = importlib.import_module("sv3dvision.core." + mod)
        if not hasattr(m, attr):
            raise SystemExit(f"no constant {name}")
        setattr(m, attr, eval(value, {}))
        print(f"constant {name} = {getattr(m, attr)!r}")


def add_tuning_arguments(ap: argparse.ArgumentParser) -> None:
    """``--half A|B``, ``--param NAME=VALUE`` (an AutoParams field) and ``--const
    MODULE.NAME=VALUE`` (a module constant of sv3dvision.core), both repeatable."""
    ap.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="an AutoParams field (e.g. distortion=False, n_samples=400); repeatable",
    )
    ap.add_argument("--half", choices=("A", "B"), help="run on one half only")
    ap.add_argument(
        "--const",
        action="append",
        default=[],
        metavar="MODULE.NAME=VALUE",
        help="set a module constant of sv3dvision.core (e.g. atlanta.MIN_SEGMENTS=8); "
        "for choosing it on half A; repeatable",
    )


def tuned_params(args: argparse.Namespace) -> AutoParams:
    """Set ``args.const`` and return the AutoParams of ``args.param``."""
    set_constants(args.const)
    return AutoParams(**{k: eval(v, {}) for k, v in (kv.split("=", 1) for kv in args.param)})
