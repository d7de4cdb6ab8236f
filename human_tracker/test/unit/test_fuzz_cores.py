"""Property tests (hypothesis, issue 12 item 8) of the tracker's ROS-free cores: scan clustering and
leg features, Kalman predict/update, association, the tracker itself. Each property: no exception,
no NaN out of finite input, the documented invariants hold. Example counts are kept small (fast
`make test`); failures print a minimal reproducing input."""
import itertools
import math

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from hypothesis.extra import numpy as hnp  # noqa: E402

from human_tracker.core.association import assign, gate_threshold, mahalanobis_squared  # noqa: E402
from human_tracker.core.leg_features import (FEATURE_NAMES, SHAPE_FEATURE_NAMES,  # noqa: E402
                                             cluster_covariances, compute_features, leg_centres,
                                             scan_features)
from human_tracker.core.motion_model import (predict_in_place, predict_many, process_noise,  # noqa: E402
                                             transition_matrix, update_many)
from human_tracker.core.scan_clustering import cluster_scan, scan_geometry_problem  # noqa: E402
from human_tracker.core.tracker import REJECTED_OFF_TIME_LINE, CameraView, Tracker  # noqa: E402
from human_tracker.core.tracker_params import TrackerParams  # noqa: E402
from human_tracker.core.types import SOURCE_CAMERA, SOURCE_LIDAR, Detection, DetectionBatch  # noqa: E402

FUZZ = settings(max_examples=150, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
F32 = np.float32

any_float = st.floats(allow_nan=True, allow_infinity=True)
finite = st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)


# --- scan clustering ------------------------------------------------------------------------------
@st.composite
def scans(draw):
    n = draw(st.integers(1, 600))
    inc = draw(st.floats(1e-3, 0.05)) * draw(st.sampled_from([1.0, -1.0]))
    angle_min = draw(st.floats(-math.pi, math.pi))
    range_min = draw(st.floats(0.0, 0.5))
    range_max = draw(st.floats(range_min + 0.1, 60.0))
    # ranges: mostly smooth objects, plus NaN / inf / negative / huge / out-of-range beams
    element = st.one_of(st.floats(0.0, 12.0), st.sampled_from([np.nan, np.inf, -np.inf, -1.0, 1e30, 0.0]))
    ranges = draw(hnp.arrays(np.float64, n, elements=element))
    if draw(st.booleans()):          # smooth arcs so that real clusters form
        ranges = np.where(np.isfinite(ranges), np.round(ranges, 0), ranges)
    gap = draw(st.floats(0.01, 1.0))
    min_points = draw(st.integers(1, 6))
    return ranges, angle_min, inc, range_min, range_max, gap, min_points


@FUZZ
@given(scans())
def test_cluster_scan_invariants(scan):
    ranges, angle_min, inc, range_min, range_max, gap, min_points = scan
    c = cluster_scan(ranges, angle_min, inc, range_min, range_max, gap=gap, min_points=min_points)
    m = c.points.shape[0]
    assert c.points.shape == (m, 2) and c.ranges.shape == (m,) and c.beam_indices.shape == (m,)
    assert np.all(np.isfinite(c.points)) and np.all(np.isfinite(c.ranges))
    assert int(c.counts.sum()) == m and np.all(c.counts >= min_points)
    np.testing.assert_array_equal(c.starts, np.concatenate(([0], np.cumsum(c.counts)[:-1])) if c.n_clusters
                                  else np.zeros(0))
    idx = c.beam_indices
    assert len(set(idx.tolist())) == m and np.all((idx >= 0) & (idx < ranges.size))
    np.testing.assert_array_equal(c.ranges, ranges[idx])
    assert np.all((c.ranges >= range_min) & (c.ranges <= range_max))
    ang = angle_min + idx * inc
    np.testing.assert_allclose(c.points, np.column_stack((c.ranges * np.cos(ang), c.ranges * np.sin(ang))),
                               atol=1e-9 * max(1.0, range_max))
    for k in range(c.n_clusters):           # consecutive points of a cluster are within the gap
        pts = c.cluster_points(k)
        assert np.all(np.hypot(*np.diff(pts, axis=0).T) <= gap + 1e-9)
    assert np.all(np.isfinite(c.centroids()))


@FUZZ
@given(st.integers(0, 5000), any_float, any_float, any_float)
def test_scan_geometry_problem_never_raises(n, angle_min, angle_max, inc):
    problem = scan_geometry_problem(n, angle_min, angle_max, inc)
    assert problem is None or isinstance(problem, str)
    if not all(math.isfinite(v) for v in (angle_min, angle_max, inc)) or inc == 0.0 or n == 0:
        assert problem is not None or (n == 1 and all(math.isfinite(v) for v in (angle_min, angle_max, inc))
                                       and inc != 0.0)


@FUZZ
@given(st.integers(2, 4000), st.floats(-math.pi, math.pi), st.floats(0.01, 2 * math.pi),
       st.booleans(), st.booleans())
def test_consistent_float32_layouts_are_accepted(n, angle_min, span, last_is_angle_max, clockwise):
    """Both conventions (angle_max = angle_min + (n-1) inc or + n inc), rounded to float32 as a driver
    publishes them, either direction: never refused (D3)."""
    steps = n - 1 if last_is_angle_max else n
    inc = span / steps * (-1.0 if clockwise else 1.0)
    angle_max = angle_min + steps * inc
    assert scan_geometry_problem(n, float(F32(angle_min)), float(F32(angle_max)), float(F32(inc))) is None


# --- leg features ---------------------------------------------------------------------------------
@st.composite
def cluster_sets(draw):
    """ScanClusters of a real scan: finite ranges of arcs, some degenerate (equal ranges, collinear)."""
    n = draw(st.integers(3, 400))
    inc = draw(st.sampled_from([math.radians(0.25), math.radians(0.5), 2 * math.pi / 450, math.radians(1.0)]))
    kind = draw(st.sampled_from(["random", "constant", "steps"]))
    if kind == "constant":
        ranges = np.full(n, draw(st.floats(0.05, 20.0)))
    else:
        ranges = draw(hnp.arrays(np.float64, n, elements=st.floats(0.05, 20.0)))
        if kind == "steps":
            ranges = np.round(ranges, 0) + 0.05
    clusters = cluster_scan(ranges, draw(st.floats(-math.pi, math.pi)), inc, 0.0, 25.0,
                            gap=draw(st.floats(0.05, 1.0)), min_points=3)
    return clusters, ranges, inc


@FUZZ
@given(cluster_sets())
def test_leg_features_are_finite_with_the_documented_shapes(scan):
    clusters, ranges, inc = scan
    k = clusters.n_clusters
    features = compute_features(clusters)
    assert features.shape == (k, len(SHAPE_FEATURE_NAMES)) and features.dtype == np.float64
    assert np.all(np.isfinite(features)), SHAPE_FEATURE_NAMES
    full = scan_features(clusters, ranges, 0.0, 25.0, inc)  # the classifier's input: shape + context
    assert full.shape == (k, len(FEATURE_NAMES)) and np.all(np.isfinite(full)), FEATURE_NAMES
    centres = leg_centres(clusters)
    assert centres.shape == (k, 2) and np.all(np.isfinite(centres))
    cov = cluster_covariances(clusters)
    assert cov.shape == (k, 2, 2) and np.all(np.isfinite(cov))
    np.testing.assert_allclose(cov, np.swapaxes(cov, 1, 2), atol=1e-12)
    if k:
        assert np.all(np.linalg.eigvalsh(cov) >= -1e-12)


# --- Kalman predict / update ---------------------------------------------------------------------
@st.composite
def filter_stacks(draw):
    n = draw(st.integers(1, 12))
    x = draw(hnp.arrays(np.float64, (n, 4), elements=st.floats(-1e3, 1e3)))
    A = draw(hnp.arrays(np.float64, (n, 4, 4), elements=st.floats(-3.0, 3.0)))
    P = A @ np.swapaxes(A, 1, 2) + 1e-4 * np.eye(4)          # symmetric positive definite
    return x, P


def assert_covariances(P):
    assert np.all(np.isfinite(P))
    np.testing.assert_allclose(P, np.swapaxes(P, 1, 2), rtol=1e-9, atol=1e-9)
    scale = np.abs(P).max(axis=(1, 2))
    assert np.all(np.linalg.eigvalsh(P).min(axis=1) >= -1e-9 * np.maximum(scale, 1.0))


@FUZZ
@given(filter_stacks(), st.floats(0.0, 5.0), st.floats(0.01, 10.0))
def test_predict_keeps_covariances_symmetric_psd_and_both_paths_agree(stack, dt, sigma_a):
    x, P = stack
    F, Q = transition_matrix(dt), process_noise(dt, sigma_a)
    xp, Pp = predict_many(x, P, F, Q)
    assert np.all(np.isfinite(xp))
    assert_covariances(Pp)
    # prediction never shrinks the uncertainty: Pp - F P F^T = Q is PSD
    assert np.all(np.linalg.eigvalsh(Q) >= -1e-12)
    x2, P2 = x.copy(), P.copy()
    predict_in_place(x2, P2, dt, Q)
    np.testing.assert_allclose(x2, xp, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(P2, Pp, rtol=1e-9, atol=1e-9)


@FUZZ
@given(filter_stacks(), st.floats(1e-4, 4.0), st.data())
def test_update_is_finite_reduces_uncertainty_and_is_exact_on_a_zero_innovation(stack, r_std, data):
    x, P = stack
    n = len(x)
    z = data.draw(hnp.arrays(np.float64, (n, 2), elements=st.floats(-1e3, 1e3)))
    R = np.eye(2) * r_std ** 2
    xu, Pu = update_many(x, P, z, R)
    assert np.all(np.isfinite(xu))
    assert_covariances(Pu)
    # P - P_updated = K S K^T is PSD: an update never adds uncertainty
    diff = P - Pu
    assert np.all(np.linalg.eigvalsh(0.5 * (diff + np.swapaxes(diff, 1, 2))).min(axis=1)
                  >= -1e-8 * np.maximum(np.abs(P).max(axis=(1, 2)), 1.0))
    x0, _ = update_many(x, P, x[:, :2].copy(), R)
    np.testing.assert_allclose(x0, x, atol=1e-9 * max(1.0, float(np.abs(x).max())))


# --- association ---------------------------------------------------------------------------------
def brute_force(d2, threshold):
    """(size, cost) of the best matching: most in-gate pairs, then least total cost."""
    n, m = d2.shape
    inside = np.isfinite(d2) & (d2 <= threshold)
    best = (0, 0.0)
    for k in range(min(n, m), 0, -1):
        for rows in itertools.combinations(range(n), k):
            for cols in itertools.permutations(range(m), k):
                if all(inside[r, c] for r, c in zip(rows, cols)):
                    cost = float(sum(d2[r, c] for r, c in zip(rows, cols)))
                    if best[0] < k or cost < best[1]:
                        best = (k, cost)
        if best[0] == k:
            return best
    return best


@FUZZ
@given(hnp.arrays(np.float64, st.tuples(st.integers(0, 4), st.integers(0, 4)),
                  elements=st.one_of(st.floats(0.0, 30.0), st.sampled_from([np.nan, np.inf]))),
       st.floats(0.1, 20.0))
def test_assignment_is_one_to_one_in_gate_and_optimal(d2, threshold):
    rows, cols = assign(d2, threshold)
    assert len(rows) == len(cols)
    assert len(set(rows.tolist())) == len(rows) and len(set(cols.tolist())) == len(cols)
    if len(rows):
        assert np.all(np.isfinite(d2[rows, cols])) and np.all(d2[rows, cols] <= threshold)
    size, cost = brute_force(d2, threshold)
    assert len(rows) == size
    assert float(d2[rows, cols].sum()) == pytest.approx(cost, rel=1e-9, abs=1e-9)


@FUZZ
@given(filter_stacks(), st.data())
def test_mahalanobis_distances_are_non_negative_and_finite(stack, data):
    x, P = stack
    det = data.draw(hnp.arrays(np.float64, (data.draw(st.integers(0, 6)), 2), elements=st.floats(-1e3, 1e3)))
    d2 = mahalanobis_squared(x[:, :2], P[:, :2, :2], det, np.eye(2) * 0.01)
    assert d2.shape == (len(x), len(det))
    assert np.all(np.isfinite(d2)) and np.all(d2 >= -1e-9)
    assert gate_threshold(0.99) == pytest.approx(-2.0 * math.log(0.01))


# --- the tracker, end to end ----------------------------------------------------------------------
VIEW = CameraView(origin=(0.0, 0.0), yaw=0.0, half_fov=math.radians(30.0), min_range=0.5, max_range=5.0)

batch_strategy = st.tuples(
    st.sampled_from([SOURCE_LIDAR, SOURCE_CAMERA]),
    st.one_of(st.floats(0.0, 0.3), st.sampled_from([-100.0, 100.0, -2.0, 5.0])),     # stamp step
    st.lists(st.tuples(st.floats(-50.0, 50.0), st.floats(-50.0, 50.0)), max_size=5),
    st.booleans())


@FUZZ
@given(st.lists(batch_strategy, max_size=60), st.sampled_from([0.0, 0.15]), st.integers(1, 3))
def test_tracker_never_produces_non_finite_or_implausible_output(steps, reorder, confirm):
    params = TrackerParams(reorder_window=reorder, clock_jump_confirm=confirm, confirm_hits=2)
    tr = Tracker(params)
    t = 1000.0
    accepted = []
    for source, step, positions, complete in steps:
        t = max(t + step, 1e-3) if abs(step) < 50 else t   # big steps: one-off bad stamps
        stamp = t + step if abs(step) >= 50 else t
        b = DetectionBatch(stamp, "odom", source, [
            Detection([x, y, 0.0], np.eye(2) * 0.02, 0.8, source) for x, y in positions], complete=complete)
        for r in tr.submit(b, VIEW if source == SOURCE_CAMERA else None):
            if r.applied:
                accepted.append(r.stamp)
            assert r.status != REJECTED_OFF_TIME_LINE or r.tracker_time is not None
        if tr.time is not None:
            assert math.isfinite(tr.time)
            for s in tr.confirmed(tr.time + 0.1):
                assert np.all(np.isfinite(s.state)) and np.all(np.isfinite(s.covariance))
                assert math.hypot(*s.velocity) <= params.max_speed * (1 + 1e-9)
                assert 0.0 <= s.confidence <= 1.0
    tr.flush()
    assert all(np.all(np.isfinite(t.x)) for t in tr.tracks)
