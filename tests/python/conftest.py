# The module under test is the one this build made: ctest puts build/python on
# PYTHONPATH (run by hand: PYTHONPATH=build/python python3 -m pytest tests/python).
import os

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WORLDS = os.path.join(REPO, "worlds")


@pytest.fixture
def world():
    return lambda name: os.path.join(WORLDS, name)
