"""Episode files, the report and the plots."""
import dataclasses
import json
import math

import numpy as np
import pytest

from helpers import straight_pass
from social_eval.core.episode import EpisodeTrace, PeopleTable
from social_eval.core.eval_params import EvalParams
from social_eval.core.metrics import compute_metrics
from social_eval.core.personal_space import PersonalSpaceParams
from social_eval.core.plots import plot_distances, plot_paths, standing_intrusion_distance
from social_eval.core.report import markdown_table, summarise, write_report
from social_eval.core.suite import evaluate_run

SPACE = PersonalSpaceParams()


def test_trace_survives_a_save_load_round_trip(tmp_path):
    trace = straight_pass(0.7)
    trace.cycle_times = np.array([0.002, 0.003])
    loaded = EpisodeTrace.load(trace.save(tmp_path / "sub" / "ep.npz"))
    assert loaded.info == trace.info
    for name in ("t", "robot_pose", "robot_twist", "person_ids", "people_xy", "people_v", "cmd", "cycle_times"):
        np.testing.assert_array_equal(getattr(loaded, name), getattr(trace, name))


def test_malformed_trace_file_is_refused_with_its_name(tmp_path):
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="bad.npz"):
        EpisodeTrace.load(bad)
    with pytest.raises(ValueError, match="missing.npz"):
        EpisodeTrace.load(tmp_path / "missing.npz")


def test_people_table_fills_absent_people_with_nan():
    table = PeopleTable()
    table.append([3], [[1.0, 2.0]], [[0.1, 0.0]])
    table.append([3, 7], [[1.1, 2.0], [5.0, 5.0]], [[0.1, 0.0], [0.0, 0.0]])
    table.append([], np.zeros((0, 2)), np.zeros((0, 2)))
    ids, xy, v = table.arrays()
    assert ids.tolist() == [3, 7] and xy.shape == (3, 2, 2)
    assert np.isnan(xy[0, 1]).all() and np.isnan(xy[2]).all()
    assert xy[1, 1].tolist() == [5.0, 5.0] and v[1, 0].tolist() == [0.1, 0.0]


def _both_variants():
    social = compute_metrics(straight_pass(1.0, social=True), SPACE, EvalParams())
    ablation = compute_metrics(straight_pass(0.5, social=False), SPACE, EvalParams())
    collided = compute_metrics(straight_pass(0.3, social=False, seed=1), SPACE, EvalParams())
    return social, ablation, collided


def test_summary_groups_by_scenario_and_variant_social_first():
    social, ablation, collided = _both_variants()
    summaries = summarise([ablation, social, collided])
    assert [(s.social, s.episodes) for s in summaries] == [(True, 1), (False, 2)]
    off = summaries[1]
    assert (off.successes, off.collisions, off.other_failures) == (1, 1, 0)
    assert off.worst_min_person_distance == pytest.approx(0.3)
    assert off.min_person_distance == pytest.approx(0.4)
    assert off.time_to_goal == pytest.approx(20.0)  # successes only


def test_markdown_table_and_json_with_nan_as_null(tmp_path):
    social, ablation, _ = _both_variants()
    json_path, md_path, table = write_report(tmp_path, [social, ablation], {"command": "test"})
    lines = table.strip().splitlines()
    assert lines[0].startswith("| scenario | social layer | success |") and len(lines) == 4
    assert "| synthetic | on | 1/1 |" in lines[2] and "| synthetic | off | 1/1 |" in lines[3]
    document = json.loads(json_path.read_text())
    assert document["episodes"][0]["cycle_time_median_ms"] is None  # NaN -> null
    assert md_path.read_text() == table
    assert markdown_table([]).count("\n") == 2


def test_plots_write_pngs_with_and_without_people(tmp_path):
    traces = [straight_pass(1.0, social=True), straight_pass(0.5, social=False)]
    walls = np.array([[[-6, 1.5], [6, 1.5]], [[-6, -1.5], [6, -1.5]]], float)
    for path in (plot_paths(tmp_path / "p.png", traces, SPACE, 64.0, walls),
                 plot_distances(tmp_path / "d.png", traces, SPACE, 64.0)):
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 5000
    empty = dataclasses.replace(traces[0], person_ids=np.zeros(0, int), people_xy=np.zeros((len(traces[0].t), 0, 2)),
                                people_v=np.zeros((len(traces[0].t), 0, 2)))
    assert plot_paths(tmp_path / "e.png", [empty], SPACE, 64.0).stat().st_size > 0
    assert plot_distances(tmp_path / "e2.png", [empty], SPACE, 64.0).stat().st_size > 0


def test_standing_intrusion_distance_matches_the_cost_threshold():
    # 252 exp(-r^2 / 0.5) = 63.5 -> r = sqrt(0.5 ln(252 / 63.5)) = 0.83018 m
    assert standing_intrusion_distance(SPACE, 64.0) == pytest.approx(0.83018, abs=1e-4)
    assert standing_intrusion_distance(SPACE, 254.0) == SPACE.body_radius


def test_evaluate_run_writes_report_and_one_plot_pair_per_scenario_seed(tmp_path):
    traces = [straight_pass(1.0, social=True), straight_pass(0.5, social=False)]
    metrics, table = evaluate_run(tmp_path, traces, SPACE, EvalParams(), {}, {"command": "x"})
    assert len(metrics) == 2 and "| synthetic |" in table
    assert sorted(p.name for p in tmp_path.glob("*.png")) == ["distance_synthetic_seed0.png", "paths_synthetic_seed0.png"]
    assert math.isfinite(json.loads((tmp_path / "results.json").read_text())["summary"][0]["path_length"])
