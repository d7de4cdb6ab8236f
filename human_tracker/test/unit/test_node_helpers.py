"""Helpers of the ROS glue (issue 12, item 6): one throttle per problem kind, counted; empty topic
names refused at startup."""
import pytest

from human_tracker.core.throttle import KindThrottle, counted
from social_common.params import topic_name_problem


def test_kind_throttle_keeps_one_period_per_kind_and_counts_what_it_hid():
    now = [0.0]
    th = KindThrottle(5.0, clock=lambda: now[0])
    assert th("a") == 1
    assert th("b") == 1                                   # another kind is not hidden by "a"
    assert th("a") is None and th("a", 3) is None
    now[0] = 5.0
    assert th("a") == 5 and th("b") == 1
    assert th.totals == {"a": 6, "b": 2}
    assert counted("x", 1) == "x" and "5 times" in counted("x", 5)


@pytest.mark.parametrize("resolved,ns,bad", [("/people", "/", False), ("/robot/people", "/robot/", False),
                                             ("", "/", True), ("/", "/", True), ("/robot", "/robot/", True),
                                             ("/robot/", "/robot/", True)])
def test_empty_topic_names_are_refused(resolved, ns, bad):
    problem = topic_name_problem("people", resolved, ns)
    assert (problem is not None) == bad
    if bad:
        assert "people" in problem
