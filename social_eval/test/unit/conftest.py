"""Puts social_eval/src (and the packages it builds on) on sys.path for the ROS-free unit tests."""
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
for sub in ("social_eval/src", "human_tracker/src", "social_sim/src", "social_common/src"):
    path = str(ROOT / sub)
    if path not in sys.path:
        sys.path.insert(0, path)
