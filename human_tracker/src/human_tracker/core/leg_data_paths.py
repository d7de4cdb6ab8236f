"""Where the shared data lives: ``$SOCIAL_NAV_SHARED`` or ``<repo root>/../shared``, and the labelled
leg scans of ../shared/data/leg_tracker_training in it."""
from __future__ import annotations

import os
from pathlib import Path


def shared_dir() -> Path:
    """The shared data directory: ``$SOCIAL_NAV_SHARED`` or ``<repo root>/../shared``."""
    env = os.environ.get("SOCIAL_NAV_SHARED")
    if env:
        return Path(env)
    return Path(__file__).resolve().parents[4].parent / "shared"


def leg_training_dir() -> Path:
    """``<shared>/data/leg_tracker_training`` (may not exist)."""
    return shared_dir() / "data" / "leg_tracker_training"
