"""Soak bookkeeping (RSS from /proc, growth, deadline misses) and start_gate's argument split."""
import math
import os

import pytest

from social_eval.core.soak import NodeSeries, deadline_misses, read_rss_kb, soak_table, summarise_node


def test_rss_is_read_from_proc_status(tmp_path):
    (tmp_path / "42").mkdir()
    (tmp_path / "42" / "status").write_text("Name:\tnavigator\nVmPeak:\t 9000 kB\nVmRSS:\t   24312 kB\n")
    assert read_rss_kb(42, tmp_path) == 24312
    assert read_rss_kb(43, tmp_path) is None  # gone
    (tmp_path / "44").mkdir()
    (tmp_path / "44" / "status").write_text("Name:\tzombie\n")
    assert read_rss_kb(44, tmp_path) is None
    assert read_rss_kb(os.getpid()) > 1000  # this process, really


def test_growth_and_slope_ignore_the_warm_up_and_restarts_are_counted():
    series = NodeSeries("/navigator")
    for k in range(13):  # every 10 s; 100 MB during warm-up, then +1 MB per sample
        rss = 50 * 1024 if k < 3 else (100 + (k - 3)) * 1024
        series.add(10.0 * k, 7 if k < 8 else 8, rss, True)
    series.add(130.0, None, None, False)
    s = summarise_node(series, warmup=30.0)
    assert (s.samples, s.alive_samples, s.restarts) == (14, 13, 1)
    assert s.rss_start_mb == pytest.approx(100.0) and s.rss_end_mb == pytest.approx(109.0)
    assert s.growth_mb == pytest.approx(9.0)
    assert s.slope_mb_per_h == pytest.approx(360.0)  # 1 MB per 10 s
    assert "| /navigator | 13/14 | 1 |" in soak_table([s])


def test_node_without_readable_memory_has_nan_summary():
    series = NodeSeries("/x")
    series.add(0.0, None, None, False)
    s = summarise_node(series, warmup=0.0)
    assert math.isnan(s.growth_mb) and s.alive_samples == 0


def test_deadline_misses_count_gaps_longer_than_one_and_a_half_periods():
    stamps = [0.0, 0.1, 0.2, 0.36, 0.46, 0.7, 0.8]
    assert deadline_misses(stamps, 0.1) == 2
    assert deadline_misses([0.0], 0.1) == 0 and deadline_misses(stamps, 0.0) == 0


def test_start_gate_splits_nodes_and_command():
    from social_eval.ros.start_gate import parse_args
    args = parse_args(["--timeout", "5", "/navigator", "/fusion", "--", "sim", "--flag", "__name:=s"])
    assert args.nodes == ["/navigator", "/fusion"] and args.command == ["sim", "--flag", "__name:=s"]
    assert args.timeout == 5.0
    with pytest.raises(SystemExit):
        parse_args(["/navigator"])
    with pytest.raises(SystemExit):
        parse_args(["/navigator", "--"])
