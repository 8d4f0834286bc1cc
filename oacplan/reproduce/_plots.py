"""Figures of the reproductions (matplotlib, Agg backend, PNG)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

from ._minimum_jerk import minimum_jerk  # noqa: E402
from ._planar_arm import PlanarArm  # noqa: E402


def _error_map(ax, points, values, title, unit, examples):
    scatter = ax.scatter(points[:, 0], points[:, 1], c=values, cmap="viridis", s=40)
    ax.plot(examples[:, 0], examples[:, 1], "r+", label="examples")
    ax.set_title(title)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    plt.colorbar(scatter, ax=ax, label=unit)


def plot_reaching(data: dict, out: Path) -> list[str]:
    """Ude Fig. 2 (the examples in Cartesian and joint space) and error maps."""
    from .reaching import LIMBS, START, duration, example

    arm = PlanarArm(LIMBS)
    fig, (cart, joint) = plt.subplots(1, 2, figsize=(11, 4.5))
    for goal in data["points"]:
        t, y, _, _ = example(arm, goal)
        p = minimum_jerk(START, goal, duration(goal), t)[0]
        cart.plot(p[:, 0], p[:, 1], "b-", lw=0.6)
        joint.plot(t, np.degrees(y), lw=0.6)
    cart.plot(*data["points"].T, "ro", mfc="none")
    cart.plot(0, 0, "ks")
    cart.set_aspect("equal")
    cart.set_title("45 minimum-jerk reaches (Cartesian)")
    joint.set_title("the same reaches in joint space")
    joint.set_xlabel("t (s)")
    joint.set_ylabel("joint angle (deg)")
    paths = [out / "reaching_examples.png"]
    fig.tight_layout()
    fig.savefig(paths[0], dpi=120)
    plt.close(fig)
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.5))
    for ax, name in zip(axes, ("constant", "quadratic", "single")):
        _error_map(ax, data["queries"], data["errors"][name][:, 0],
                   f"{name}: joint error (eq. 18)", "deg", data["points"])
    fig.tight_layout()
    paths.append(out / "reaching_errors.png")
    fig.savefig(paths[1], dpi=120)
    plt.close(fig)
    return [str(p) for p in paths]


def plot_throwing(data: dict, out: Path) -> list[str]:
    """The example joint trajectories and landing-error maps."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for t, y, *_ in data["examples"]:
        ax.plot(t, np.degrees(y), lw=0.6)
    ax.set_title("45 example throws (yaw, shoulder, elbow)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("joint angle (deg)")
    paths = [out / "throwing_examples.png"]
    fig.tight_layout()
    fig.savefig(paths[0], dpi=120)
    plt.close(fig)
    errors = data["errors"]["quadratic"]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    for ax, c, name in zip(axes, (0, 1, 2), ("DMP, ABM", "DMP, Euler", "B-spline")):
        _error_map(ax, data["baskets"], errors[:, c], f"{name}: landing error", "cm",
                   data["points"])
    fig.tight_layout()
    paths.append(out / "throwing_errors.png")
    fig.savefig(paths[1], dpi=120)
    plt.close(fig)
    return [str(p) for p in paths]
