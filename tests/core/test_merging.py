"""Collinear merging."""

import numpy as np

from sv3dvision.core.merging import default_tolerances, merge_collinear

TOL = dict(angle_tol_deg=1.0, dist_tol_px=1.0, gap_tol_px=20.0, mini_length_px=8.0)


def pieces_of(p, q, n, gap, rng, jitter=0.2):
    p, q = np.asarray(p, float), np.asarray(q, float)
    t = np.linspace(0, 1, n + 1)
    L = np.linalg.norm(q - p)
    out = []
    for a, b in zip(t[:-1], t[1:]):
        a2 = a + 0.5 * gap / L
        b2 = b - 0.5 * gap / L
        s = np.r_[p + a2 * (q - p), p + b2 * (q - p)] + rng.normal(0, jitter, 4)
        out.append(s)
    return np.array(out)


def test_pieces_of_one_edge_are_joined():
    rng = np.random.default_rng(1)
    a = pieces_of((10, 10), (410, 110), 5, 6.0, rng)
    b = pieces_of((50, 300), (450, 280), 4, 8.0, rng)
    res = merge_collinear(np.vstack([a, b]), **TOL)
    assert len(res.segments) == 2
    assert sorted(len(g) for g in res.groups) == [4, 5]
    L = np.hypot(res.segments[:, 2] - res.segments[:, 0], res.segments[:, 3] - res.segments[:, 1])
    assert np.allclose(
        sorted(L), sorted([np.hypot(400, 20) - 8.0, np.hypot(400, 100) - 6.0]), atol=1.0
    )


def test_parallel_neighbours_and_far_gaps_stay_apart():
    s = np.array(
        [
            [0, 0, 100, 0],
            [0, 3.0, 100, 3.0],  # parallel, 3 px apart
            [150, 0, 250, 0],  # collinear but 50 px gap
            [0, 50, 100, 50],
            [100, 50, 200, 53.5],
        ]
    )  # 2 deg kink
    res = merge_collinear(s, **TOL)
    assert len(res.segments) == 5


def test_mini_segments_are_kept_apart():
    s = np.array([[0, 0, 100, 0], [103, 0, 108, 0], [300, 300, 305, 303.0]])
    res = merge_collinear(s, **TOL)
    assert list(res.mini) == [1, 2]
    assert len(res.segments) == 1


def test_tolerances_grow_with_image_size():
    small, large = default_tolerances(640, 480), default_tolerances(6000, 4000)
    assert large["dist_tol_px"] > small["dist_tol_px"]
    assert large["gap_tol_px"] > small["gap_tol_px"]
    assert large["mini_length_px"] > small["mini_length_px"]


def test_empty_input():
    res = merge_collinear(np.zeros((0, 4)), **TOL)
    assert res.segments.shape == (0, 4) and res.groups == []


def test_merged_segment_keeps_the_pieces_orientation():
    # pieces running right-to-left merge into one segment running right-to-left
    s = np.array([[200.0, 10.0, 101.0, 10.5], [99.0, 10.5, 0.0, 11.0]])
    res = merge_collinear(s, **TOL)
    assert len(res.segments) == 1
    m = res.segments[0]
    assert m[0] > m[2]
    np.testing.assert_allclose(m[[0, 2]], [200.0, 0.0], atol=0.01)


def test_connected_components_match_scipy_on_random_graphs():
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components as cc_scipy

    from sv3dvision.core.merging import connected_components

    rng = np.random.default_rng(0)
    for n, e in ((1, 0), (5, 0), (50, 30), (300, 250), (300, 600), (1000, 400)):
        ii, jj = rng.integers(0, n, e), rng.integers(0, n, e)
        k_ref, lab_ref = cc_scipy(coo_matrix((np.ones(e), (ii, jj)), shape=(n, n)), directed=False)
        k, lab = connected_components(n, ii, jj)
        assert k == k_ref and np.array_equal(lab, lab_ref)
    # a long chain (the worst case of label propagation) is one component
    k, lab = connected_components(200, np.arange(199), np.arange(1, 200))
    assert k == 1 and not lab.any()
