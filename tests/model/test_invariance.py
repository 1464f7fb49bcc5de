"""No measurement's value or σ changes when nothing but names, labels or display settings
change (issue 14, item 4): over the bundled sample and the synthetic golden scenes, every
point and measurement renamed (seeded random names), every measurement labelled, the
point order kept, the solve gives the same numbers bit for bit."""

from __future__ import annotations

import random
import string
from dataclasses import replace

import pytest

from sv3dvision.core.scene import MeasurementSpec, PointSpec, ReferenceSpec
from sv3dvision.core.solve import solve_scene
from sv3dvision.io.project import load_project
from sv3dvision.model import commands
from sv3dvision.model.controller import Controller
from sv3dvision.resources import resource_path

from ..core.golden_cases import CASES

SEEDS = range(3)
SYNTHETIC = [name for name in CASES if name.startswith("synthetic") or name == "box_640_noisy"]


def _names(rng: random.Random, n: int, spaces: bool = False) -> list[str]:
    """``n`` distinct names a user might type (letters, digits, accents, dashes; spaces
    too for labels: a point name has none)."""
    alphabet = string.ascii_letters + string.digits + "_-éñ°·" + (" " if spaces else "")
    out: set[str] = set()
    while len(out) < n:
        out.add(
            rng.choice(string.ascii_letters) + "".join(rng.choices(alphabet, k=rng.randint(0, 12)))
        )
    return sorted(out, key=lambda _: rng.random())


def _numbers(solution, ids) -> list[tuple]:
    by_id = {m.id: m for m in solution.measurements}
    return [(by_id[i].value, by_id[i].sigma) for i in ids]


@pytest.mark.parametrize("seed", SEEDS)
def test_renaming_and_labelling_the_samples_points_and_measurements_changes_no_number(seed):
    project = load_project(resource_path("samples", "room.project.json"), with_image=False).project
    project.image.width, project.image.height = 1920, 1080
    c = Controller(project)
    mids = [m.id for m in c.project.measurements]
    before = _numbers(c.solution, mids)
    assert all(v is not None and s is not None for v, s in before)
    rng = random.Random(seed)
    new = _names(rng, len(c.project.points))
    old_points = list(c.project.points)
    for old, name in zip(old_points, new):
        c.apply(commands.rename_point(old, name))
    for mid, label in zip(mids, _names(rng, len(mids), spaces=True)):
        c.apply(commands.set_measurement_label(mid, label))
    # display settings are not in the solve: the point σ is, and is left alone
    assert list(c.project.points) == new[: len(old_points)]
    assert _numbers(c.solution, mids) == before
    problems = [(p.code, p.severity) for p in c.solution.problems]
    c.undo()
    assert [(p.code, p.severity) for p in c.solution.problems] == problems


def _renamed(inp, rng: random.Random):
    """The scene with every point and measurement id replaced by a random name."""
    new = _names(rng, len(inp.points) + len(inp.measurements))
    pmap = dict(zip(inp.points, new))
    mmap = {m.id: n for m, n in zip(inp.measurements, new[len(inp.points) :])}

    def sub(t):
        if t is None:
            return None
        return pmap[t] if isinstance(t, str) else [pmap[q] for q in t]

    points = {
        pmap[pid]: replace(p, id=pmap[pid], through=sub(p.through)) for pid, p in inp.points.items()
    }
    refs = [
        ReferenceSpec(tuple(pmap[q] for q in r.points), r.length, r.sigma) for r in inp.references
    ]
    meas = [
        MeasurementSpec(mmap[m.id], m.kind, [pmap[q] for q in m.points]) for m in inp.measurements
    ]
    return replace(inp, points=points, references=refs, measurements=meas), mmap


@pytest.mark.parametrize("case", SYNTHETIC)
@pytest.mark.parametrize("seed", SEEDS)
def test_renaming_every_id_of_a_synthetic_scene_changes_no_number(case, seed):
    inp = CASES[case]()
    base = solve_scene(inp)
    renamed, mmap = _renamed(inp, random.Random(seed))
    again = solve_scene(renamed)
    ids = [m.id for m in inp.measurements]
    got = {m.id: (m.value, m.sigma) for m in again.measurements}
    assert [got[mmap[i]] for i in ids] == _numbers(base, ids)
    assert [(p.code, p.severity) for p in again.problems] == [
        (p.code, p.severity) for p in base.problems
    ]


def test_point_spec_is_a_dataclass_replace_accepts():
    # the renaming above relies on dataclasses.replace over the solver's specs
    p = PointSpec("a", (1.0, 2.0), on="horizontal", through="b")
    assert replace(p, id="c", through="d") == PointSpec("c", (1.0, 2.0), "horizontal", "d")
