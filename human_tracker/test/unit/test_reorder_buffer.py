"""The tracker's reorder buffer on its own: stamp order, ties, release boundary, clear while releasing."""
from human_tracker.core.reorder_buffer import ReorderBuffer


def test_items_leave_in_stamp_order_and_ties_in_push_order():
    buf = ReorderBuffer()
    for stamp, item in [(0.3, "c"), (0.1, "a"), (0.2, "b1"), (0.2, "b2"), (0.0, "first")]:
        buf.push(stamp, item)
    assert len(buf) == 5 and buf.oldest_stamp() == 0.0
    assert list(buf.pop_until()) == ["first", "a", "b1", "b2", "c"]
    assert len(buf) == 0 and buf.oldest_stamp() is None


def test_release_includes_the_boundary_stamp_and_keeps_the_newer_items():
    buf = ReorderBuffer()
    for k in range(5):
        buf.push(0.1 * k, k)
    assert list(buf.pop_until(0.2)) == [0, 1, 2]
    assert list(buf.pop_until(0.15)) == []             # nothing older left
    assert buf.oldest_stamp() == 0.30000000000000004 and len(buf) == 2


def test_a_late_item_older_than_the_held_ones_leaves_first():
    buf = ReorderBuffer()
    buf.push(1.0, "scan")
    buf.push(0.9, "late camera frame")
    assert list(buf.pop_until(1.0)) == ["late camera frame", "scan"]


def test_clear_by_the_consumer_ends_the_release():
    buf = ReorderBuffer()
    for k in range(4):
        buf.push(float(k), k)
    out = []
    for item in buf.pop_until():
        out.append(item)
        if item == 1:
            buf.clear()                                 # e.g. the tracker resets on a clock jump
    assert out == [0, 1] and len(buf) == 0
    buf.push(5.0, "after")                              # usable again
    assert list(buf.pop_until(5.0)) == ["after"]
