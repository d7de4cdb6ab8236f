"""The Python port of the social layer's personal-space cost against values worked out by hand."""
import math
import re
from pathlib import Path

import numpy as np
import pytest

from social_common.params import ParameterError
from social_eval.core.personal_space import (LETHAL_COST, PersonalSpaceParams, load_personal_space_params,
                                             max_personal_space_cost, personal_space_cost, params_from_layer_config)

ROOT = Path(__file__).resolve().parents[3]
P = PersonalSpaceParams()


def cost(person, velocity, query):
    return int(personal_space_cost(P, np.array(person, float), np.array(velocity, float), np.array(query, float)))


def test_standing_person_cost_matches_hand_computation():
    # r = 0.6 m: f = exp(-0.36 / (2 * 0.25)) = exp(-0.72) = 0.486752; 252 f = 122.66 -> round 123
    assert cost([0, 0], [0, 0], [0.6, 0.0]) == 123
    # r = 1.0 m: exp(-2) = 0.135335; 252 f = 34.10 -> 34 (the same in any direction)
    assert cost([1, 2], [0.05, 0], [1.0, 3.0]) == 34


def test_walking_person_front_reaches_farther_than_rear():
    # 1 m/s along +x: sigma_h = max(2 * 1, 0.5) = 2, sigma_s = 4/3, sigma_r = 1.
    # front (2, 0): exp(-4 / 8) = 0.606531 -> 152.85 -> 153; rear (-1, 0): exp(-1 / 2) -> 153
    assert cost([0, 0], [1, 0], [2.0, 0.0]) == 153
    assert cost([0, 0], [1, 0], [-1.0, 0.0]) == 153
    # side (0, 1): exp(-1 / (2 * 16/9)) = exp(-0.28125) = 0.754840 -> 190.22 -> 190
    assert cost([0, 0], [1, 0], [0.0, 1.0]) == 190
    # (1, 1): exp(-(1/8 + 9/32)) = exp(-0.40625) = 0.666144 -> 167.87 -> 168
    assert cost([0, 0], [1, 0], [1.0, 1.0]) == 168
    # 2 m ahead vs 2 m behind: exp(-0.5) -> 153 vs exp(-2) -> 34
    assert cost([0, 0], [1, 0], [2.0, 0.0]) > cost([0, 0], [1, 0], [-2.0, 0.0]) == 34


def test_heading_follows_the_velocity():
    # walking +y at 1 m/s: 2 m ahead is (0, 2) -> 153 as above; (2, 0) is 2 m to the side:
    # exp(-4 / (2 * 16/9)) = exp(-1.125) = 0.324652 -> 81.81 -> 82
    assert cost([0, 0], [0, 1], [0.0, 2.0]) == 153
    assert cost([0, 0], [0, 1], [2.0, 0.0]) == 82


def test_slow_walker_uses_sigma_min():
    # 0.2 m/s: sigma_h = max(0.4, 0.5) = 0.5; 0.5 m ahead: exp(-0.25 / 0.5) = exp(-0.5) -> 153
    assert cost([0, 0], [0.2, 0], [0.5, 0.0]) == 153


def test_body_radius_is_lethal_including_its_edge():
    assert cost([0, 0], [0, 0], [0.2, 0.0]) == LETHAL_COST
    assert cost([0, 0], [1, 0], [0.0, 0.25]) == LETHAL_COST
    # just outside: exp(-0.0676 / 0.5) = exp(-0.1352) = 0.873541 -> 220.13 -> 220
    assert cost([0, 0], [0, 0], [0.26, 0.0]) == 220


def test_costs_below_the_cutoff_are_zero():
    # 1.2 m: exp(-2.88) = 0.056135 -> 14.15 -> 14 (>= 10); 1.3 m: exp(-3.38) = 0.034047 -> 8.58 -> 9 (< 10)
    assert cost([0, 0], [0, 0], [1.2, 0.0]) == 14
    assert cost([0, 0], [0, 0], [1.3, 0.0]) == 0


def test_non_finite_person_gives_no_cost():
    assert cost([math.nan, 0], [0, 0], [0.0, 0.0]) == 0
    assert cost([0, 0], [math.inf, 0], [0.0, 0.0]) == 0


def test_max_over_people_and_vectorised_queries():
    grid = np.array([[0.6, 0.0], [5.6, 0.0], [3.0, 0.0]])
    out = max_personal_space_cost(P, np.array([[0, 0], [5, 0]]), np.zeros((2, 2)), grid)
    assert out.tolist() == [123, 123, 0]


def test_defaults_equal_the_cpp_struct_and_the_yaml():
    header = (ROOT / "social_layer/include/social_layer/core/personal_space_params.h").read_text()
    for name, value in re.findall(r"double (\w+) = ([^;]+);", header):
        assert getattr(P, name) == pytest.approx(eval(value)), name  # "2.0 / 3.0" etc.
    assert load_personal_space_params(ROOT / "config/social_layer.yaml") == P


def test_bad_parameters_are_refused_with_the_key_named(tmp_path):
    with pytest.raises(ParameterError, match="sigma_static"):
        params_from_layer_config({"sigma_static": -1.0})
    with pytest.raises(ParameterError, match="sigma_typo"):
        params_from_layer_config({"sigma_typo": 1.0})
    with pytest.raises(ParameterError, match="cannot read"):
        load_personal_space_params(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("- a list\n")
    with pytest.raises(ParameterError, match="mapping"):
        load_personal_space_params(bad)


def test_contour_polygon_reaches_the_analytic_threshold_distances():
    from social_eval.core.personal_space import contour_polygon
    # cost >= 64 <=> exponent <= ln(252 / 63.5) = 1.37840: standing r = 0.5 sqrt(2 * 1.3784) = 0.830 m;
    # walking 1 m/s along +x: ahead 2 sqrt(2 * 1.3784) = 3.321 m, behind 1.660 m (0.02 m radial steps)
    standing = contour_polygon(P, np.zeros(2), np.zeros(2), 64)
    assert np.allclose(np.hypot(*standing.T), 0.83, atol=0.021)
    walking = contour_polygon(P, np.zeros(2), np.array([1.0, 0.0]), 64)
    assert walking[:, 0].max() == pytest.approx(3.321, abs=0.021)
    assert walking[:, 0].min() == pytest.approx(-1.660, abs=0.021)
    assert np.array_equal(walking[0], walking[-1])  # closed
