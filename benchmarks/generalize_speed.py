"""Time per ``ExampleLibrary.generalize(query)`` beside a direct eq. 11 implementation.

Libraries: Ude's 45-example reaching library (2 DOF, 50 basis functions, 2-D query),
and 1,000 and 10,000 synthetic examples in a 2-D query space (planar point reaches of
varying goal and duration, 2 DOF, 50 basis functions, 200-400 samples each).

The direct implementation is Ude eq. 11 as written: at each query it finds the same
examples (same support search and kernel), builds the weighted least-squares system from their
raw samples (phase, basis matrix, forcing targets of eq. 9) and solves it; the library
instead sums normal-equation terms computed once at ``add``.  Both return the same
weights (the difference is printed).  The search, the B-spline maps and the DMP are the
same for both, so the ratio is the cost of touching raw samples at query time.

Usage: ``python benchmarks/generalize_speed.py [--quick]`` (``--quick``: 1,000 examples
only, fewer queries).  Targets (issue 3): <= 50 us per query for 45 examples, <= 1 ms for
10,000.  BLAS threads are limited to one: the systems are 50 x 50, where threading only
adds synchronization (and this machine's two cores are shared).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import copy  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from oacplan.dmp import ExampleLibrary  # noqa: E402
from oacplan.dmp._basis import basis_centres, basis_matrix, basis_widths  # noqa: E402
from oacplan.dmp._canonical import phase  # noqa: E402
from oacplan.dmp._formulation import forcing_targets  # noqa: E402
from oacplan.dmp._learning import solve_weights  # noqa: E402
from oacplan.reproduce import reaching  # noqa: E402
from oacplan.reproduce._minimum_jerk import minimum_jerk  # noqa: E402
from oacplan.reproduce._planar_arm import PlanarArm  # noqa: E402

N_BASIS = 50


class DirectEq11:
    """Ude eq. 11 from the raw samples at every query (the reference implementation)."""

    def __init__(self, library: ExampleLibrary, raw: list[tuple]):
        self.library = library
        self.raw = raw                       # per example: t, y, yd, ydd
        self.centres = basis_centres(N_BASIS, library.alpha_x)
        self.widths = basis_widths(self.centres)

    def weights(self, query: np.ndarray) -> np.ndarray:
        prepared = self.library._prepare()
        group = prepared["clusters"][None]
        index, kernel = group.support.weights(query)
        rows, targets = [], []
        for k, weight in zip(group.members[index], kernel, strict=True):
            t, y, yd, ydd = self.raw[k]
            tau = t[-1] - t[0]
            x = phase(t - t[0], tau, self.library.alpha_x)
            root = np.sqrt(weight)
            rows.append(root * basis_matrix(x, self.centres, self.widths))
            targets.append(root * forcing_targets(
                self.library.formulation, y[-1] - y, y[-1] - y[0], yd, ydd, x[:, None],
                tau, self.library.stiffness, self.library.damping))
        design = np.concatenate(rows)
        return solve_weights(design.T @ design, design.T @ np.concatenate(targets))

    def generalize(self, query: np.ndarray):
        """The same DMP as the library's: same maps, same template."""
        prepared = self.library._prepare()
        weights = self.weights(query)
        tau, goal, start = self.library._maps(query, prepared["clusters"][None])
        dmp = copy.copy(prepared["template"])
        dmp.weights, dmp.start, dmp.goal, dmp.tau = weights, start, goal, tau
        return dmp


def reaching_library(model: str) -> tuple[ExampleLibrary, list[tuple], np.ndarray]:
    arm = PlanarArm(reaching.LIMBS)
    library = ExampleLibrary(n_basis=N_BASIS, model=model)
    raw = []
    for goal in reaching.grid(reaching.CORNERS, reaching.SPACING):
        raw.append(reaching.example(arm, goal))
        library.add(goal, *raw[-1])
    queries = np.random.default_rng(0).uniform(*reaching.CORNERS, (2000, 2))
    return library, raw, queries


def synthetic_library(n_examples: int, model: str, seed: int = 1
                      ) -> tuple[ExampleLibrary, list[tuple], np.ndarray]:
    """Point reaches from the origin to goals uniform in the unit square; the kernel width
    is set so that about 20 examples fall inside the support, as on the reaching grid."""
    rng = np.random.default_rng(seed)
    goals = rng.uniform(0.0, 1.0, (n_examples, 2))
    width = float(np.sqrt(20.0 / (np.pi * n_examples)))
    library = ExampleLibrary(n_basis=N_BASIS, kernel_width=width, model=model)
    raw = []
    for goal in goals:
        total = 0.8 + 0.8 * np.linalg.norm(goal)
        t = np.linspace(0.0, total, int(round(total / 0.005)) + 1)
        p, pd, pdd = minimum_jerk(np.zeros(2), goal, total, t)
        raw.append((t, p, pd, pdd))
        library.add(goal, t, p, pd, pdd)
    queries = rng.uniform(0.1, 0.9, (500, 2))
    return library, raw, queries


def per_query(generalize, queries: np.ndarray) -> tuple[float, float]:
    """Seconds per call: wall-clock and this process's CPU time (the machine is shared;
    CPU time leaves out the time spent waiting for a core)."""
    generalize(queries[0])
    wall, cpu = time.perf_counter(), time.process_time()
    for q in queries:
        generalize(q)
    return ((time.perf_counter() - wall) / len(queries),
            (time.process_time() - cpu) / len(queries))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    sizes = [1000] if args.quick else [1000, 10000]
    cases = [("reaching, 45 examples", lambda m: reaching_library(m))]
    cases += [(f"synthetic, {n} examples", lambda m, n=n: synthetic_library(n, m))
              for n in sizes]
    print(f"{'library':26s} {'model':10s} {'support':>7s} {'library us':>16s} "
          f"{'direct eq.11 us':>18s} {'ratio':>6s} {'max |dw|/|w|':>13s}")
    print(f"{'':26s} {'':10s} {'':7s} {'wall':>8s}{'cpu':>8s} {'wall':>9s}{'cpu':>9s}")
    for name, build in cases:
        for model in ("constant", "linear", "quadratic"):
            library, raw, queries = build(model)
            if args.quick:
                queries = queries[:200]
            library.generalize(queries[0])
            support = np.mean([len(library._prepare()["clusters"][None].support.weights(q)[0])
                               for q in queries[:100]])
            ours = per_query(library.generalize, queries)
            line = (f"{name:26s} {model:10s} {support:7.1f} "
                    f"{ours[0] * 1e6:8.1f}{ours[1] * 1e6:8.1f}")
            if model == "constant":        # eq. 11 as written is the locally constant model
                direct = DirectEq11(library, raw)
                theirs = per_query(direct.generalize, queries[:max(20, len(queries) // 10)])
                error = max(np.abs(library.generalize(q).weights - direct.weights(q)).max()
                            / np.abs(direct.weights(q)).max() for q in queries[:20])
                line += (f" {theirs[0] * 1e6:9.1f}{theirs[1] * 1e6:9.1f}"
                         f" {theirs[1] / ours[1]:6.1f} {error:13.1e}")
            print(line, flush=True)
    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")


if __name__ == "__main__":
    main()
