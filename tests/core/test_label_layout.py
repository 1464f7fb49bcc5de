"""Label placement on the canvas (pure function: anchors and sizes in, boxes out)."""

from __future__ import annotations

import numpy as np

from sv3dvision.core.label_layout import leader_end, place_labels


def _intersect(a, b) -> bool:
    return min(a[2], b[2]) > max(a[0], b[0]) and min(a[3], b[3]) > max(a[1], b[1])


def _no_overlaps(boxes) -> None:
    for i in range(len(boxes)):
        for j in range(i + 1, len(boxes)):
            assert not _intersect(boxes[i], boxes[j]), (i, j, boxes[i], boxes[j])


def _inside(boxes, viewport) -> None:
    x0, y0, x1, y1 = viewport
    assert np.all(boxes[:, 0] >= x0) and np.all(boxes[:, 1] >= y0)
    assert np.all(boxes[:, 2] <= x1) and np.all(boxes[:, 3] <= y1)


def test_labels_of_nearby_anchors_do_not_overlap_and_stay_in_the_viewport():
    viewport = (0.0, 0.0, 800.0, 600.0)
    # a cluster of anchors (door corners, a measurement's middle) and one at the right edge,
    # where the usual place (right of the anchor) would be cut off
    anchors = [(400, 300), (404, 302), (410, 296), (398, 310), (402, 290), (795, 100), (5, 595)]
    sizes = [(180, 16), (120, 16), (90, 16), (150, 16), (60, 16), (200, 16), (70, 16)]
    boxes, leader = place_labels(anchors, sizes, viewport)
    assert boxes.shape == (7, 4)
    np.testing.assert_allclose(boxes[:, 2] - boxes[:, 0], [w for w, _ in sizes])
    _no_overlaps(boxes)
    _inside(boxes, viewport)
    # the one at the edge is shifted inside, next to its anchor and not over it
    x0, y0, x1, y1 = boxes[5]
    assert not (x0 <= 795 <= x1 and y0 <= 100 <= y1) and not leader[5]


def test_a_label_alone_sits_beside_its_anchor_upper_right():
    boxes, leader = place_labels([(100, 100)], [(50, 14)], (0, 0, 500, 500), gap=6)
    np.testing.assert_allclose(boxes[0], [106, 80, 156, 94])
    assert not leader[0]


def test_labels_keep_off_the_obstacles_and_far_ones_get_a_leader():
    # the usual places of the second label are taken by the first and by markers
    obstacles = [(100, 80, 300, 96), (0, 100, 300, 130), (40, 60, 100, 120)]
    boxes, leader = place_labels([(100, 100)], [(60, 14)], (0, 0, 400, 400), obstacles)
    for ob in obstacles:
        assert not _intersect(boxes[0], ob)
    end = leader_end((100, 100), boxes[0])
    assert boxes[0][0] <= end[0] <= boxes[0][2] and boxes[0][1] <= end[1] <= boxes[0][3]


def test_random_sparse_scenes_have_no_overlaps():
    rng = np.random.default_rng(3)
    viewport = (0.0, 0.0, 1200.0, 800.0)
    for _ in range(20):
        n = 25
        anchors = rng.uniform([0, 0], [1200, 800], (n, 2))
        sizes = np.column_stack([rng.uniform(40, 200, n), np.full(n, 16.0)])
        markers = np.hstack([anchors - 5, anchors + 5])
        boxes, _ = place_labels(anchors, sizes, viewport, markers)
        _no_overlaps(boxes)
        _inside(boxes, viewport)
        for b in boxes:
            assert not any(_intersect(b, m) for m in markers)


def test_a_label_pushed_by_the_edge_does_not_cover_its_own_anchor():
    # in the top right corner the usual place (upper right) is pushed over the anchor
    boxes, _ = place_labels([(395, 5)], [(120, 16)], (0, 0, 400, 400))
    x0, y0, x1, y1 = boxes[0]
    assert not (x0 <= 395 <= x1 and y0 <= 5 <= y1)
    _inside(boxes, (0, 0, 400, 400))


def test_when_there_is_no_room_every_label_is_still_placed_inside():
    viewport = (0.0, 0.0, 100.0, 40.0)
    boxes, _ = place_labels([(50, 20)] * 10, [(80, 16)] * 10, viewport)
    assert boxes.shape == (10, 4) and np.all(np.isfinite(boxes))
    _inside(boxes, viewport)
