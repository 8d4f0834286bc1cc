"""Suite-wide rules: a test that starts the simulator is marked ``sim``, so that
``pytest -m "not sim"`` is the fast subset without it; hypothesis draws the same
examples on every run and machine (a property test that fails, fails again)."""

from __future__ import annotations

import pytest
from hypothesis import settings

settings.register_profile("repeatable", derandomize=True)
settings.load_profile("repeatable")


@pytest.fixture(autouse=True)
def _simulator_only_in_sim_tests(request, monkeypatch):
    if request.node.get_closest_marker("sim") is not None:
        return
    from oacplan.world.bullet import pybullet

    def connect(*args, **kwargs):
        raise AssertionError("this test starts the simulator: mark it @pytest.mark.sim")

    monkeypatch.setattr(pybullet, "connect", connect)
