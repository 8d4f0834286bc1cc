"""Figures of the reproductions (matplotlib, Agg backend, PNG)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402

from ._minimum_jerk import minimum_jerk  # noqa: E402
from ._planar_arm import PlanarArm  # noqa: E402


def _save(fig, path: Path, dpi: int = 120) -> str:
    """Lay ``fig`` out, write it to ``path`` as PNG and free it."""
    fig.tight_layout()
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return str(path)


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
    paths = [_save(fig, out / "reaching_examples.png")]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.5))
    for ax, name in zip(axes, ("constant", "quadratic", "single"), strict=True):
        _error_map(ax, data["queries"], data["errors"][name][:, 0],
                   f"{name}: joint error (eq. 18)", "deg", data["points"])
    paths.append(_save(fig, out / "reaching_errors.png"))
    return paths


def plot_throwing(data: dict, out: Path) -> list[str]:
    """The example joint trajectories and landing-error maps."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for t, y, *_ in data["examples"]:
        ax.plot(t, np.degrees(y), lw=0.6)
    ax.set_title("45 example throws (yaw, shoulder, elbow)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("joint angle (deg)")
    paths = [_save(fig, out / "throwing_examples.png")]
    errors = data["errors"]["quadratic"]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4))
    for ax, c, name in zip(axes, (0, 1, 2), ("DMP, ABM", "DMP, Euler", "B-spline"), strict=True):
        _error_map(ax, data["baskets"], errors[:, c], f"{name}: landing error", "cm",
                   data["points"])
    paths.append(_save(fig, out / "throwing_errors.png"))
    return paths


def plot_mirroring(results: dict, out: Path) -> list[str]:
    """Fig. 2: old (left) and new (right), goal before onset (top) and during (bottom)."""
    from .mirroring import DEMO_GOAL, FORMULATIONS, GOALS

    fig, axes = plt.subplots(2, 2, figsize=(10, 8), sharex=True, sharey=True)
    for col, formulation in enumerate(FORMULATIONS):
        for row, during in enumerate((False, True)):
            ax = axes[row, col]
            for name, goal in GOALS.items():
                y = results[formulation, name, during]["y"]
                original = goal is DEMO_GOAL
                line, = ax.plot(y[:, 0], y[:, 1], "-" if original else "--",
                                color="k" if original else None,
                                lw=1.5 if original else 1.0, label=name)
                ax.plot(*goal, "o", ms=4, color=line.get_color())
            when = "during the movement" if during else "before onset"
            ax.set_title(f"{FORMULATIONS[formulation]}: goal changed {when}")
            ax.set_xlabel("Y1 (m)")
            ax.set_ylabel("Y2 (m)")
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    return [_save(fig, out / "mirroring.png", dpi=110)]


def plot_square(results: dict, out: Path) -> list[str]:
    """Fig. 5 (a) and (b) for both formulations, and the acceleration at the switches."""
    from .square import CORNERS, FORMULATIONS, FRACTIONS

    fig, axes = plt.subplots(1, 4, figsize=(20, 5))
    traj, switches = (results["schaal", 0.8][k] for k in ("trajectory", "switches"))
    bounds = [0, *switches, len(traj.t)]
    for k in range(len(bounds) - 1):
        part = traj.y[bounds[k]:bounds[k + 1] + 1]
        axes[0].plot(part[:, 0], part[:, 1], "b-" if k % 2 == 0 else "r--", lw=1.5)
    axes[0].set_title("(a) switch at 0.8 tau ('schaal')")
    for ax, formulation in zip(axes[1:3], FORMULATIONS, strict=True):
        for i, fraction in enumerate(FRACTIONS):
            shade = 0.75 * i / (len(FRACTIONS) - 1)
            y = results[formulation, fraction]["trajectory"].y
            ax.plot(y[:, 0], y[:, 1], color=(shade, shade, 1.0), lw=1.2,
                    label=f"{fraction:.1f} tau")
        ax.set_title(f"(b) switching times, '{formulation}'")
        ax.legend(fontsize=7)
    for ax in axes[:3]:
        ax.plot(*np.vstack([[0.0, 0.0], CORNERS]).T, "ko", ms=5)
        ax.set_aspect("equal")
        ax.set_xlabel("Y1 (m)")
        ax.set_ylabel("Y2 (m)")
    data = results["schaal", 0.7]
    xv, rest = data["naive"]
    t = data["trajectory"].t
    for ydd, style, label in ((rest[2], "g:", "restart from rest"),
                              (xv[2], "r--", "position + velocity"),
                              (data["trajectory"].ydd, "b-", "sequencer (+ acceleration)")):
        axes[3].plot(t[:len(ydd)], ydd[:, 0], style, lw=1.2, label=label)
    axes[3].set_title("acceleration Y1 at the switches (0.7 tau, 'schaal')")
    axes[3].set_xlabel("t (s)")
    axes[3].set_ylabel("m/s^2")
    axes[3].legend(fontsize=8)
    return [_save(fig, out / "square.png", dpi=110)]
