"""``oacplan learn DEMO.csv --name NAME [--variant V]`` / ``oacplan learn --all``: fit DMPs
from demonstrations into the library, and learn the movements generalized from examples
into their files (:mod:`oacplan.oac.learn`).

Prints one line per DMP written.  Exit 0; 2 on bad input (nothing written then).
"""

from __future__ import annotations

from oacplan.cli import positive_int
from oacplan.errors import InputError


def register(subparsers, help: str) -> None:
    parser = subparsers.add_parser(
        "learn", help=help,
        description="Fit a Cartesian DMP to a demonstration CSV (t,x,y,z,qw,qx,qy,qz,gripper),"
                    " save it in LIBRARY/dmps/ and point the primitive's movement at it "
                    "(demo: and dmp:), editing the primitive file in place.  --all refits "
                    "every single-demonstration movement of the library from its demo and "
                    "learns every movement generalized from examples (demos:) into "
                    "LIBRARY/dmps/ (its dmp:), which a run then reads instead of learning.")
    parser.add_argument("demo", nargs="?", metavar="DEMO.csv", help="the demonstration")
    parser.add_argument("--name", help="the primitive (its name: in library/primitives)")
    parser.add_argument("--variant", help="the variant of a primitive with variants")
    parser.add_argument("--library", default="library", metavar="DIR",
                        help="the library folder (default: ./library)")
    parser.add_argument("--n-basis", type=positive_int, metavar="N",
                        help="basis functions (default 50; with --all, each DMP's current)")
    parser.add_argument("--all", action="store_true",
                        help="refit every movement of the library from its demonstration(s)")
    parser.set_defaults(func=run)


def run(args) -> int:
    from oacplan.oac.learn import DEFAULT_N_BASIS, learn_library, learn_movement

    if args.all:
        if args.demo or args.name or args.variant:
            raise InputError("--all refits the whole library: give no DEMO.csv, --name or "
                             "--variant with it", field="--all")
        learned = learn_library(args.library, args.n_basis)
    else:
        if not args.demo or not args.name:
            raise InputError("expected DEMO.csv and --name NAME (or --all)",
                             field="DEMO.csv" if not args.demo else "--name")
        learned = [learn_movement(args.demo, args.library, args.name, args.variant,
                                  args.n_basis or DEFAULT_N_BASIS)]
    for item in learned:
        source = item.demo if item.demo is not None else f"{len(item.examples)} examples"
        print(f"{item.dmp}  ({item.n_basis} basis functions) from {source}  -> "
              f"{item.primitive}")
    return 0
