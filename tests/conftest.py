"""Suite-wide rules: a test that starts the simulator is marked ``sim``, so that
``pytest -m "not sim"`` is the fast subset without it."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True)
def _simulator_only_in_sim_tests(request, monkeypatch):
    if request.node.get_closest_marker("sim") is not None:
        return
    from oacplan.world.bullet import pybullet

    def connect(*args, **kwargs):
        raise AssertionError("this test starts the simulator: mark it @pytest.mark.sim")

    monkeypatch.setattr(pybullet, "connect", connect)
