"""``oacplan demo --out DIR``: learn DMPs from analytic demonstrations and generalize them.

Learns a joint DMP from a minimum-jerk movement and a curved 3-D path, and a Cartesian
DMP (position, rotating orientation, gripper) from one demonstration; generalizes them
to a new goal, a new start, a slower tau, a goal changed mid-movement and a point
obstacle; writes PNG plots to DIR and prints the measured errors.  The plots are made in
memory and written only when all are done, so a failure leaves nothing half-written.
"""

from __future__ import annotations

import io
from pathlib import Path

from oacplan.errors import InputError


def register(subparsers, help: str) -> None:
    parser = subparsers.add_parser(
        "demo", help=help,
        description="Learn joint and Cartesian DMPs from analytic demonstrations, "
                    "generalize them (goal, start, tau, goal change, obstacle), write PNG "
                    "plots to DIR and print the measured errors.")
    parser.add_argument("--out", default="oacplan-demo", metavar="DIR",
                        help="folder for the plots (created; default: oacplan-demo)")
    parser.set_defaults(func=run)


def run(args) -> int:
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise InputError("expected a directory (or a path to create), got a file",
                         field="--out")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from oacplan.reproduce.dmp_demo import showcase

    rows, figures = showcase(plt)
    blobs = {}
    for name, figure in figures.items():
        buffer = io.BytesIO()
        figure.savefig(buffer, format="png", dpi=90)
        plt.close(figure)
        blobs[name] = buffer.getvalue()
    try:
        out.mkdir(parents=True, exist_ok=True)
        for name, blob in blobs.items():
            (out / name).write_bytes(blob)
    except OSError as error:
        raise InputError(f"cannot write the plots: {error.strerror}", file=str(out),
                         field="--out") from None
    width = max(len(name) for name, _, _ in rows)
    for name, value, unit in rows:
        print(f"{name:<{width}}  {value:10.3g} {unit}")
    print(f"plots: {', '.join(str(out / name) for name in blobs)}")
    return 0
