"""The simulated LiDAR: range limits, laser pose, noise and dropout (the ray caster itself: social_common)."""
import math

import numpy as np
import pytest

from social_common.params import ParameterError, from_mapping
from social_sim.core.raycast import Lidar, LidarParams

NO_SEGS = (np.zeros((0, 2)), np.zeros((0, 2)))
NO_CIRCLES = np.zeros((0, 3))


def ideal_lidar(**kw):
    params = LidarParams(noise_sigma=0.0, dropout_probability=0.0, **kw)
    return Lidar(params, np.random.default_rng(0))


def test_range_limits_give_rep117_infinities():
    lidar = ideal_lidar(range_min=0.5, range_max=6.0)
    far = (np.array([[8.0, -50.0]]), np.array([[8.0, 50.0]]))
    scan = lidar.scan(0.0, (0.0, 0.0, 0.0), *far, NO_CIRCLES)
    forward = np.abs(scan.angle_min + scan.angle_increment * np.arange(len(scan.ranges))) < 0.3
    assert np.all(np.isposinf(scan.ranges[forward]))
    near = np.array([[0.3, 0.0, 0.05]])
    scan = lidar.scan(0.0, (0.0, 0.0, 0.0), *NO_SEGS, near)
    idx = int(np.argmin(np.abs(scan.angle_min + scan.angle_increment * np.arange(len(scan.ranges)))))
    assert np.isneginf(scan.ranges[idx])


def test_scan_follows_laser_pose_in_map():
    lidar = ideal_lidar()
    wall = (np.array([[-5.0, 4.0]]), np.array([[5.0, 4.0]]))
    scan = lidar.scan(0.0, (0.0, 1.0, math.pi / 2), *wall, NO_CIRCLES)
    angles = scan.angle_min + scan.angle_increment * np.arange(len(scan.ranges))
    idx = int(np.argmin(np.abs(angles)))           # laser x axis points to map +y
    assert scan.ranges[idx] == pytest.approx(3.0, abs=1e-5)


def test_ld19_defaults_and_dataset_configuration():
    ld19 = LidarParams()
    assert ld19.num_beams == 450 and math.degrees(ld19.angle_increment) == pytest.approx(0.8)
    assert (ld19.rate_hz, ld19.range_min, ld19.range_max) == (10.0, 0.02, 12.0)
    wide = from_mapping(LidarParams, {"fov": math.radians(270.0), "num_beams": 768})
    angles = wide.beam_angles()
    assert len(angles) == 768 and angles[0] == pytest.approx(-math.radians(135.0))
    assert angles[-1] < math.radians(135.0)


def test_noise_has_configured_sigma_and_dropouts_read_nan():
    params = LidarParams(noise_sigma=0.01, dropout_probability=0.05, num_beams=2000)
    lidar = Lidar(params, np.random.default_rng(3))
    room = (np.array([[-3.0, -3.0], [3.0, -3.0], [3.0, 3.0], [-3.0, 3.0]]),
            np.array([[3.0, -3.0], [3.0, 3.0], [-3.0, 3.0], [-3.0, -3.0]]))
    ideal = lidar.ideal_ranges((0.0, 0.0, 0.0), *room, NO_CIRCLES)
    errors, dropped = [], []
    for k in range(10):
        scan = lidar.scan(0.1 * k, (0.0, 0.0, 0.0), *room, NO_CIRCLES)
        dropped.append(np.isnan(scan.ranges).mean())
        ok = np.isfinite(scan.ranges)
        errors.append(scan.ranges[ok] - ideal[ok])
    errors = np.concatenate(errors)
    assert np.std(errors) == pytest.approx(0.01, rel=0.1)
    assert abs(np.mean(errors)) < 0.001
    assert np.mean(dropped) == pytest.approx(0.05, abs=0.01)


def test_dropout_value_inf_is_configurable():
    params = LidarParams(dropout_probability=1.0, dropout_value="inf")
    scan = Lidar(params, np.random.default_rng(0)).scan(0.0, (0, 0, 0), *NO_SEGS, np.array([[1.0, 0.0, 0.1]]))
    assert np.all(np.isposinf(scan.ranges))


@pytest.mark.parametrize("key,value", [("num_beams", 1), ("range_min", 20.0), ("dropout_value", "zero"),
                                       ("dropout_probability", 1.5), ("fov", 7.0)])
def test_invalid_lidar_parameters_are_refused_with_the_key(key, value):
    with pytest.raises(ParameterError, match=key):
        from_mapping(LidarParams, {key: value})
