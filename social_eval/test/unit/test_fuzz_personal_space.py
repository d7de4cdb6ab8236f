"""Property tests (hypothesis, issue 12 item 8) of the personal-space port (social_eval.core
.personal_space, the numpy twin of social_layer's C++ model): no exception and no NaN from finite
input; costs are integers in {0} U [cutoff, amplitude] U {254}; lethal inside the body radius and
only there (or where the Gaussian rounds to the lethal value); the cost never rises along a ray away
from the person; mirror symmetry about the heading; the max over people dominates each person."""
import math

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from hypothesis.extra import numpy as hnp  # noqa: E402

from social_eval.core.personal_space import (LETHAL_COST, PersonalSpaceParams, contour_polygon,  # noqa: E402
                                             max_personal_space_cost, personal_space_cost,
                                             personal_space_value)

FUZZ = settings(max_examples=150, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def params(draw):
    amplitude = draw(st.floats(1.0, 252.0))
    p = PersonalSpaceParams(
        amplitude=amplitude, cutoff=draw(st.floats(1.0, amplitude)),
        sigma_static=draw(st.floats(0.05, 3.0)), static_speed_threshold=draw(st.floats(0.0, 0.5)),
        velocity_scale=draw(st.floats(0.05, 5.0)), sigma_min=draw(st.floats(0.05, 3.0)),
        side_ratio=draw(st.floats(0.1, 3.0)), rear_ratio=draw(st.floats(0.1, 3.0)),
        body_radius=draw(st.floats(0.0, 1.0)))
    p.validate()
    return p


coord = st.floats(-100.0, 100.0)
velocity = st.tuples(st.floats(-20.0, 20.0), st.floats(-20.0, 20.0))
queries = hnp.arrays(np.float64, st.tuples(st.integers(0, 50), st.just(2)), elements=st.floats(-120.0, 120.0))


@FUZZ
@given(params(), st.tuples(coord, coord), velocity, queries)
def test_cost_is_finite_integer_in_the_documented_range(p, xy, v, q):
    value = personal_space_value(p, np.array(xy), np.array(v), q)
    assert value.shape == q.shape[:-1] and np.all(np.isfinite(value))
    assert np.all((value >= 0.0) & (value <= 1.0))
    cost = personal_space_cost(p, np.array(xy), np.array(v), q)
    assert cost.shape == q.shape[:-1] and cost.dtype.kind == "i"
    ok = (cost == 0) | ((cost >= p.cutoff) & (cost <= math.floor(p.amplitude + 0.5))) | (cost == LETHAL_COST)
    assert np.all(ok), cost[~ok]
    d = np.hypot(q[:, 0] - xy[0], q[:, 1] - xy[1]) if len(q) else np.zeros(0)
    assert np.all(cost[d <= p.body_radius * (1 - 1e-12)] == LETHAL_COST)


@FUZZ
@given(params(), st.tuples(coord, coord), velocity, st.floats(0.0, 2 * math.pi))
def test_cost_never_rises_along_a_ray_and_is_mirror_symmetric(p, xy, v, angle):
    xy, v = np.array(xy), np.array(v)
    radii = np.linspace(p.body_radius + 1e-6, p.body_radius + 8.0, 200)
    ray = xy + radii[:, None] * np.array([math.cos(angle), math.sin(angle)])
    cost = personal_space_cost(p, xy, v, ray)
    assert np.all(np.diff(cost) <= 0), cost
    # mirror the ray about the heading axis (static: any axis): same costs
    speed = math.hypot(*v)
    heading = math.atan2(v[1], v[0]) if speed >= p.static_speed_threshold else 0.0
    mirrored = xy + radii[:, None] * np.array([math.cos(2 * heading - angle), math.sin(2 * heading - angle)])
    other = personal_space_cost(p, xy, v, mirrored)
    assert np.all(np.abs(other.astype(int) - cost.astype(int)) <= 1)     # rounding at the .5 boundary


@FUZZ
@given(params(), hnp.arrays(np.float64, st.tuples(st.integers(0, 5), st.just(2)), elements=coord),
       st.data(), queries)
def test_max_over_people_dominates_each_and_absent_people_cost_nothing(p, people, data, q):
    vel = data.draw(hnp.arrays(np.float64, people.shape, elements=st.floats(-20.0, 20.0)))
    total = max_personal_space_cost(p, people, vel, q)
    assert total.shape == q.shape[:-1] and np.all((total >= 0) & (total <= LETHAL_COST))
    for xy, v in zip(people, vel):
        assert np.all(total >= personal_space_cost(p, xy, v, q))
    nan_people = np.full((2, 2), np.nan)
    assert np.all(max_personal_space_cost(p, nan_people, nan_people, q) == 0)
    assert np.all(personal_space_cost(p, np.array([np.inf, 0.0]), np.zeros(2), q) == 0)


@settings(max_examples=60, deadline=None, database=None)
@given(params(), st.tuples(coord, coord), velocity, st.floats(1.0, 254.0))
def test_contour_polygon_is_finite_closed_and_around_the_person(p, xy, v, level):
    poly = contour_polygon(p, np.array(xy), np.array(v), level)
    assert poly.shape[1] == 2 and np.all(np.isfinite(poly))
    np.testing.assert_array_equal(poly[0], poly[-1])
    assert np.all(np.hypot(poly[:, 0] - xy[0], poly[:, 1] - xy[1]) <= 6.0 + 1e-9)
