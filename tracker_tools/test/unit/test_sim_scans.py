"""Simulated leg-training recordings: names, the scans' layout and their true legs."""
import numpy as np

from human_tracker.core.sim_leg_labels import label_sim_clusters
from tracker_tools.core.sim_scans import SIM_LIDARS, SimRecipe, SimRun, iter_sim_scans, leg_scan


def test_sim_runs_name_their_recording():
    assert SimRun("crowd_hall.yaml", 3, "768x270", True).name == \
        "social_sim:crowd_hall:768x270:driving:seed3"


def test_leg_scan_ends_at_the_last_beam():
    scan = leg_scan(np.ones(4, dtype=np.float32), -0.3, 0.2, 0.02, 12.0)
    assert (scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max) == (-0.3, 0.2, 0.02, 12.0)
    assert np.isclose(scan.angle_max, 0.3) and scan.ranges.dtype == float


def test_simulated_recording_has_the_layout_and_labels_its_visible_legs():
    run = SimRun("leg_training_clutter.yaml", seed=1, lidar="768x270", duration=1.0)
    scans = list(iter_sim_scans(run, stride=5))
    fov, beams = SIM_LIDARS["768x270"]
    assert len(scans) == 2                                    # 10 Hz for 1 s, every 5th
    for item in scans:
        assert item.scan.ranges.size == beams and item.sequence == run.name
        assert np.isclose(item.scan.angle_max - item.scan.angle_min, fov * (beams - 1) / beams)
        assert item.legs.shape == (item.leg_radius.size, 2) and item.visible.any()
    _, labels, _, _ = label_sim_clusters(scans[0])
    assert labels.sum() >= 2                                  # someone's legs are in sight


def test_the_shipped_recipe_names_existing_worlds_and_layouts():
    from tracker_tools.core.sim_scans import social_sim_worlds_dir
    recipe = SimRecipe()
    assert all((social_sim_worlds_dir() / w).is_file() for w in recipe.worlds)
    assert set(recipe.lidars) <= set(SIM_LIDARS) and not set(recipe.seeds) & set(recipe.test_seeds)
