"""Saving and loading, and phase stopping (Ijspeert 2002)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dmp_demos import curved_path, rotating_pose
from oacplan.dmp import DMP, CartesianDMP

T = np.linspace(0.0, 1.0, 501)


@pytest.mark.parametrize("formulation", ["pastor", "ude"])
def test_dmp_save_load_roundtrip(tmp_path, formulation):
    dmp = DMP.learn(T, curved_path(T), n_basis=30, formulation=formulation, alpha_g=7.0)
    path = tmp_path / "dmp.npz"
    dmp.save(path)
    loaded = DMP.load(path)
    assert loaded.parameters().keys() == dmp.parameters().keys()
    for key, value in dmp.parameters().items():
        np.testing.assert_array_equal(loaded.parameters()[key], value)
    np.testing.assert_array_equal(loaded.rollout(goal=[1, 0, 0]).y, dmp.rollout(goal=[1, 0, 0]).y)


def test_cartesian_save_load_roundtrip(tmp_path):
    position, q = rotating_pose(T)
    dmp = CartesianDMP.learn(T, position, q, gripper=np.full((501, 1), 0.03))
    path = tmp_path / "cartesian.npz"
    dmp.save(path)
    loaded = CartesianDMP.load(path)
    a, b = dmp.rollout(), loaded.rollout()
    np.testing.assert_array_equal(a.quaternion, b.quaternion)
    np.testing.assert_array_equal(a.gripper, b.gripper)
    with pytest.raises(ValueError, match=r"^path: expected a saved DMP, got 'CartesianDMP'"):
        DMP.load(path)


def test_phase_stopping_follows_its_formula():
    dmp = DMP.learn(T, curved_path(T))
    state, offset, gain, dt = dmp.initial_state(), np.array([0.02, 0.0, 0.0]), 1e3, 0.002
    for _ in range(100):
        state = dmp.step(state, dt, actual=state.y + offset, phase_stop_gain=gain)
    # tau x' = -alpha_x x / (1 + gain |e|^2) with a constant error
    expected = math.exp(-dmp.alpha_x * 100 * dt / (dmp.tau * (1 + gain * 0.02 ** 2)))
    assert state.phase == pytest.approx(expected, rel=1e-12)
    free = dmp.initial_state()
    for _ in range(100):
        free = dmp.step(free, dt)
    assert free.phase == pytest.approx(math.exp(-dmp.alpha_x * 0.2 / dmp.tau), rel=1e-12)
    assert state.phase > free.phase


def test_phase_stopping_waits_for_a_held_robot():
    dmp = DMP.learn(T, curved_path(T))
    state = dmp.initial_state()
    held = dmp.start.copy()
    for _ in range(250):                               # the robot does not move
        state = dmp.step(state, 0.002, actual=held)
    free = dmp.rollout(dt=0.002, duration=0.5)
    # the plan ran ahead less than it would have without stopping
    assert np.linalg.norm(state.y - dmp.start) < 0.7 * np.linalg.norm(free.y[-1] - dmp.start)
    assert state.phase > 3 * free_phase(dmp, 0.5)


def free_phase(dmp, t):
    """Open-loop phase x(t) = exp(-alpha_x t / tau) (Ude eq. 6)."""
    return math.exp(-dmp.alpha_x * t / dmp.tau)


def _npz(path, members: dict[str, bytes]):
    """An NPZ archive with the given raw ``.npy`` members (stored uncompressed)."""
    import zipfile
    with zipfile.ZipFile(path, "w") as archive:
        for name, data in members.items():
            archive.writestr(name, data)
    return path


def _npy(array: np.ndarray, shape: tuple | None = None) -> bytes:
    """``array`` as .npy bytes, its header claiming ``shape`` when given."""
    import io
    stream = io.BytesIO()
    header = np.lib.format.header_data_from_array_1_0(array)
    if shape is not None:
        header["shape"] = shape
    np.lib.format.write_array_header_1_0(stream, header)
    stream.write(array.tobytes())
    return stream.getvalue()


def test_saved_files_are_checked_before_their_arrays_are_allocated(tmp_path):
    import tracemalloc
    dmp = DMP.learn(T, curved_path(T), n_basis=10)
    good = {f"{key}.npy": _npy(np.asarray(value)) for key, value in dmp.parameters().items()}
    good["kind.npy"] = _npy(np.asarray("DMP"))
    assert DMP.load(_npz(tmp_path / "good.npz", good)).parameters()["tau"] == dmp.tau
    # a header that claims 1e11 x 3 weights (2.4 TB) over the 240 bytes stored
    huge = dict(good, **{"weights.npy": _npy(dmp.weights, (10 ** 11, 3))})
    tracemalloc.start()
    with pytest.raises(ValueError, match=r"weights.npy: the header claims shape "
                                         r"\(100000000000, 3\) \(2400000000000 bytes\)"):
        DMP.load(_npz(tmp_path / "huge.npz", huge))
    assert tracemalloc.get_traced_memory()[1] < 10 ** 7        # bytes at the peak
    tracemalloc.stop()
    nan = dmp.weights.copy()
    nan[3, 1] = np.nan
    for members, match in [
            (dict(good, **{"weights.npy": _npy(nan)}), r"weights.npy: expected finite"),
            (dict(good, **{"weights.npy": _npy(np.array([object()], dtype=object))}),
             r"weights.npy: expected numbers or text"),
            (dict(good, **{"weights.npy": _npy(dmp.weights)[:-8]}),
             r"weights.npy: the header claims shape \(10, 3\) \(240 bytes\), the archive "
             r"holds 232"),
            (dict(good, **{"notes.txt": b"hello"}), r"notes.txt: expected only .npy members"),
            ({k: v for k, v in good.items() if k != "weights.npy"},
             r"expected the parameters of a DMP")]:
        with pytest.raises(ValueError, match=match):
            DMP.load(_npz(tmp_path / "bad.npz", members))
    (tmp_path / "cut.npz").write_bytes((tmp_path / "good.npz").read_bytes()[:300])
    with pytest.raises(ValueError, match=r"not a readable NPZ archive"):
        DMP.load(tmp_path / "cut.npz")
    with pytest.raises(OSError):
        DMP.load(tmp_path / "missing.npz")
