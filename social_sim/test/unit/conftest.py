"""Shared fixtures for the social_sim core tests (no ROS needed)."""
from pathlib import Path

import pytest

WORLDS = Path(__file__).resolve().parents[2] / "worlds"


@pytest.fixture
def worlds_dir() -> Path:
    return WORLDS
