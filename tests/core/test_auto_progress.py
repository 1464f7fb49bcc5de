"""Progress reports and cancelling of analyze_image (a plain callback, no Qt)."""

import numpy as np
import pytest

from sv3dvision.core.auto import STAGE_DONE, analyze_image
from tests.fixtures.auto import box_room

STAGE_ORDER = ["segments", "merging", "clustering", "distortion", "vps", "calibration", "done"]


@pytest.fixture(scope="module")
def rooms():
    # the plain room, and a distorted one whose alternation runs rounds of its own
    return {
        "plain": box_room.render().image,
        "distorted": box_room.render(width=480, height=360, f=380.0, k1=-0.12, seed=2).image,
    }


def _record(image, stop_at=None):
    """Run with a callback that records its calls and answers False at call ``stop_at``."""
    calls = []

    def cb(stage, fraction):
        calls.append((stage, fraction))
        return len(calls) - 1 != stop_at

    return analyze_image(image, progress=cb), calls


def _figures(r):
    return (
        r.segments.tolist(),
        r.labels,
        {a: v.h.tolist() for a, v in r.vps.items()},
        r.k1,
        r.k2,
        None if r.calibration is None else r.calibration.K.tolist(),
        [(p.code, p.message) for p in r.problems],
    )


@pytest.mark.parametrize("name", ["plain", "distorted"])
def test_stages_reported_in_order_with_growing_fractions(rooms, name):
    r, calls = _record(rooms[name])
    assert r.ok, r.problems
    stages = [s for s, _ in calls]
    # each stage once, in the pipeline's order; only the distortion repeats (its rounds)
    distinct = [s for i, s in enumerate(stages) if i == 0 or s != stages[i - 1]]
    assert distinct == STAGE_ORDER
    assert stages.count("distortion") >= 1
    fr = np.array([f for _, f in calls])
    assert np.all((fr >= 0) & (fr <= 1)) and np.all(np.diff(fr) > 0)
    assert fr[-1] == 1.0
    # every stage's own boundary is at its documented share
    for s, f in calls:
        if s != "distortion":
            assert f == STAGE_DONE[s]


def test_distorted_room_reports_the_alternation_rounds(rooms):
    _, calls = _record(rooms["distorted"])
    assert [s for s, _ in calls].count("distortion") >= 2


def test_callback_does_not_change_the_result(rooms):
    for image in rooms.values():
        plain = analyze_image(image)
        r, _ = _record(image)
        assert _figures(r) == _figures(plain)


@pytest.mark.parametrize("name", ["plain", "distorted"])
def test_cancel_at_each_boundary_gives_cancelled_and_no_lines(rooms, name):
    _, calls = _record(rooms[name])
    # every boundary but the final "done" (nothing is left to stop there)
    for i in range(len(calls) - 1):
        r, seen = _record(rooms[name], stop_at=i)
        assert len(seen) == i + 1, "the pipeline went on after the callback said stop"
        assert not r.ok
        assert [p.code for p in r.problems] == ["cancelled"]
        assert r.problems[0].severity == "error" and "cancelled" in r.problems[0].message
        assert len(r.segments) == 0 and r.labels == [] and len(r.is_mini) == 0
        assert r.vps == {} and r.frame is None and r.calibration is None and r.horizon is None
        assert r.counts == {}
        assert (r.width, r.height) == rooms[name].shape[1::-1]


def test_answer_at_done_is_ignored(rooms):
    r, calls = _record(rooms["plain"])
    r2, _ = _record(rooms["plain"], stop_at=len(calls) - 1)
    assert r2.ok and _figures(r2) == _figures(r)


def test_callback_returning_none_goes_on(rooms):
    calls = []
    r = analyze_image(rooms["plain"], progress=lambda s, f: calls.append(s))
    assert r.ok and calls[-1] == "done"


def test_early_error_still_ends_at_done():
    calls = []
    r = analyze_image(
        np.full((100, 100), 128, np.uint8), progress=lambda s, f: calls.append((s, f)) or True
    )
    assert [p.code for p in r.problems] == ["blank_image"]
    assert calls == [("done", 1.0)]
