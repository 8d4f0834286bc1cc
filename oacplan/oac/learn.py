"""Learning a primitive's movement from a demonstration into the library (``oacplan learn``).

:func:`learn_movement` fits a :class:`~oacplan.dmp.CartesianDMP` (position, quaternion,
gripper; Pastor eq. 6 with weights by least squares, Pastor eq. 8) to a demonstration
CSV, saves it to ``LIBRARY/dmps/NAME[_VARIANT].npz`` and points the primitive's movement
at it::

    movement:
      demo: ../demos/pour.csv    # what it was learned from (provenance)
      dmp: ../dmps/pour.npz      # the learned DMP
      goal: ...

The primitive file is *edited*, not rewritten: the new ``demo`` and ``dmp`` values
replace the old ones at the positions the YAML composer reports, and a missing ``dmp``
entry is inserted as a line after the ``demo`` line (or after its value in a flow
mapping).  Everything else -- comments, key order, layout -- stays byte for byte; a YAML
dump would lose the comments, which carry the library's reasons.  The edited text is
read back as a primitive before it replaces the file, and both files are written to a
temporary name and renamed (:func:`os.replace`), the DMP first: an interrupted or
refused run leaves the library as it was.

:func:`learn_library` refits every single-demonstration movement of a library from the
demonstration it names (with the number of basis functions of its current DMP file), and
learns every movement generalized from examples (``demos:``, Ude section 3) into its
``dmp:`` file (:mod:`oacplan.oac.learned_examples`: the examples' normal-equation terms
and DMPs, with a digest of the inputs; the ``dmp`` entry is inserted after ``query``
when missing), so ``library/`` is reproducible from ``library/demos``.  Fitting is
deterministic and the files carry no time stamp, so a refit of an unchanged library
changes no byte.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import yaml

from oacplan.dmp import CartesianDMP
from oacplan.errors import InputError
from oacplan.oac import learned_examples
from oacplan.oac.demonstration import parse_demonstration, read_bytes, read_demonstration
from oacplan.oac.library import Library, load_library
from oacplan.oac.movement import Movement
from oacplan.oac.primitive import read_primitive
from oacplan.oac.source import YNode, read_yaml

DMP_FOLDER = "dmps"
DEFAULT_N_BASIS = 50


@dataclass(frozen=True)
class Learned:
    """What one learning run wrote: the primitive file, the DMP file, and what it was
    learned from: the demonstration, or the examples' files (``demo`` None then)."""

    primitive: Path
    dmp: Path
    demo: Path | None
    n_basis: int
    examples: tuple[Path, ...] = ()


def fit(demo_file: str | Path, n_basis: int = DEFAULT_N_BASIS) -> CartesianDMP:
    """The Cartesian DMP of a demonstration CSV (:class:`InputError` on a bad file)."""
    demo = read_demonstration(demo_file)
    try:
        return CartesianDMP.learn(demo.t, demo.position, demo.orientation,
                                  demo.gripper[:, None], n_basis=n_basis)
    except ValueError as error:
        field = "n_basis" if str(error).startswith("n_basis") else None
        raise InputError(f"cannot learn a DMP: {error}", file=str(demo.file),
                         field=field) from None


def learn_movement(demo_file: str | Path, library: str | Path, name: str,
                   variant: str | None = None, n_basis: int = DEFAULT_N_BASIS) -> Learned:
    """Fit ``demo_file`` and make it the movement of primitive ``name`` (``variant``).

    Parameters
    ----------
    demo_file : path
        The demonstration CSV (:mod:`oacplan.oac.demonstration`).
    library : path
        The library folder (holding ``library.yaml``) or that file.
    name, variant : str
        The primitive and, for a primitive with variants, the variant whose movement is
        learned; a variant without a movement of its own uses the primitive's.
    n_basis : int
        Basis functions of the DMP.

    Raises
    ------
    InputError
        Bad CSV (at its line and column), unknown primitive or variant, a movement
        generalized from examples; nothing is written then.
    """
    loaded = load_library(library)
    node, primitive_file, target = _movement_node(loaded, name, variant)
    demo_path = Path(demo_file).resolve()
    dmp = fit(demo_path, n_basis)
    dmp_path = loaded.file.parent / DMP_FOLDER / f"{target}.npz"
    text = primitive_file.read_text(encoding="utf-8")
    edited = _edit(text, node, {"demo": _relative(demo_path, primitive_file),
                                "dmp": _relative(dmp_path, primitive_file)})
    _write(dmp.save, dmp_path, edited, primitive_file, loaded, variant, demo_path)
    return Learned(primitive_file, dmp_path, demo_path, dmp.linear.n_basis)


def learn_examples(library: str | Path, name: str, variant: str | None = None,
                   n_basis: int = DEFAULT_N_BASIS) -> Learned:
    """Learn the examples of primitive ``name`` (``variant``), a movement generalized from
    examples, into ``LIBRARY/dmps/NAME[_VARIANT].npz`` and name that file as the
    movement's ``dmp`` (:mod:`oacplan.oac.learned_examples`).

    Raises
    ------
    InputError
        A bad demonstration (at its line and column), an unknown primitive or variant,
        a movement that is not generalized from examples; nothing is written then.
    """
    loaded = load_library(library)
    node, primitive_file, target = _movement_node(loaded, name, variant)
    movement = _movement_of(loaded, name, variant)
    if not movement.examples:
        raise node.error("this movement is not generalized from examples (demos:): learn "
                         "its demonstration with DEMO.csv --name")
    sources = [read_bytes(e.file) for e in movement.examples]
    demos = [parse_demonstration(e.file, data)
             for e, data in zip(movement.examples, sources, strict=True)]
    try:
        learned = learned_examples.learn(
            movement, demos, [learned_examples.file_digest(d) for d in sources], n_basis)
    except ValueError as error:
        raise node.error(f"cannot learn the examples: {error}") from None
    dmp_path = loaded.file.parent / DMP_FOLDER / f"{target}.npz"
    text = primitive_file.read_text(encoding="utf-8")
    edited = _edit(text, node, {"dmp": _relative(dmp_path, primitive_file)}, examples=True)
    _write(lambda path: learned_examples.save(learned, path), dmp_path, edited,
           primitive_file, loaded, variant, None)
    return Learned(primitive_file, dmp_path, None, n_basis,
                   tuple(e.file for e in movement.examples))


def _write(save, dmp_path: Path, edited: str, primitive_file: Path, library: Library,
           variant: str | None, demo: Path | None) -> None:
    """Write the DMP file (by ``save(path)``) and the edited primitive file, both through
    a temporary file renamed into place after the edited text read back as a primitive
    that names them: an interrupted or refused run leaves the library as it was."""
    dmp_path.parent.mkdir(parents=True, exist_ok=True)
    dmp_temp = dmp_path.with_name(f".{dmp_path.name}.tmp")
    yaml_temp = primitive_file.with_name(f".{primitive_file.name}.tmp")
    try:
        save(dmp_temp)
        yaml_temp.write_text(edited, encoding="utf-8")
        _check(yaml_temp, library, variant, demo, dmp_path)
        os.replace(dmp_temp, dmp_path)
        os.replace(yaml_temp, primitive_file)
    finally:
        for temp in (dmp_temp, yaml_temp):
            temp.unlink(missing_ok=True)


def learn_library(library: str | Path, n_basis: int | None = None) -> list[Learned]:
    """Refit every single-demonstration movement of ``library`` from its ``demo`` and
    learn every movement generalized from examples into its file.

    ``n_basis`` defaults, per movement, to that of its current file (so a choice made
    with ``oacplan learn --n-basis`` survives a refit), else :data:`DEFAULT_N_BASIS`.
    """
    loaded = load_library(library)
    targets: list[tuple[str, str | None, Movement]] = []
    for primitive in loaded.primitives.values():
        own = {v.name for v in primitive.variants if _has_own_movement(primitive.file, v.name)}
        for variant in primitive.variants:
            movement = variant.movement
            if movement.demo is None and not movement.examples:
                continue              # a DMP without its demonstration
            key: tuple[str, str | None] = (primitive.name, variant.name)
            if variant.name is not None and variant.name not in own:
                key = (primitive.name, None)    # the primitive's shared movement
            if key not in [t[:2] for t in targets]:
                targets.append((*key, movement))
    learned = []
    for name, variant_name, movement in targets:
        basis = _current_basis(movement) if n_basis is None else n_basis
        if movement.examples:
            learned.append(learn_examples(loaded.file, name, variant_name, basis))
        else:
            assert movement.demo is not None
            learned.append(learn_movement(movement.demo, loaded.file, name, variant_name,
                                          basis))
    return learned


def _current_basis(movement: Movement) -> int:
    """The basis functions of the movement's current file, else the default (an
    unreadable old file is simply replaced)."""
    if movement.dmp is not None and movement.dmp.is_file():
        try:
            if movement.examples:
                return learned_examples.load(movement.dmp).n_basis
            return CartesianDMP.load(movement.dmp).linear.n_basis
        except (ValueError, OSError):
            pass
    return DEFAULT_N_BASIS


# -- finding the movement in the file --------------------------------------------------

def _movement_node(library: Library, name: str, variant: str | None
                   ) -> tuple[YNode, Path, str]:
    """The ``movement`` node to edit, its file, and the DMP file's stem."""
    primitive = library.primitives.get(name)
    if primitive is None:
        where = read_yaml(library.file).mapping().get("primitives")
        raise InputError(f"unknown primitive '{name}' (the library has "
                         f"{', '.join(library.primitives) or 'none'})",
                         file=str(library.file), line=where.mark.line if where else None,
                         column=where.mark.column if where else None, field="--name")
    root = read_yaml(primitive.file).mapping()
    variants = root["variants"].mapping() if "variants" in root else {}
    if variant is None:
        if variants and "movement" not in root:
            raise root["variants"].key.error(
                f"primitive '{name}' has variants ({', '.join(variants)}): give --variant")
        if "movement" not in root:
            raise InputError(f"primitive '{name}' has no movement", file=str(primitive.file))
        return root["movement"], primitive.file, name
    if variant not in variants:
        where = root["variants"].key if variants else root["name"]
        raise where.error(f"unknown variant '{variant}' of primitive '{name}' (variants: "
                          f"{', '.join(variants) or 'none'})")
    fields = variants[variant].mapping()
    if "movement" not in fields:
        raise variants[variant].error(
            f"variant '{variant}' has no movement of its own (it uses the primitive's): "
            "learn without --variant, or write the variant's movement first")
    return fields["movement"], primitive.file, f"{name}_{variant}"


def _movement_of(library: Library, name: str, variant: str | None) -> Movement:
    """The loaded movement that :func:`_movement_node` found in the file."""
    primitive = library.primitives[name]
    return next(v.movement for v in primitive.variants if variant in (None, v.name))


def _has_own_movement(file: Path, variant: str | None) -> bool:
    if variant is None:
        return True
    variants = read_yaml(file).mapping()["variants"].mapping()
    return "movement" in variants[variant].mapping()


# -- editing the text --------------------------------------------------------------------

def _relative(path: Path, primitive_file: Path) -> str:
    """``path`` relative to the primitive file's folder, as paths in files are written."""
    return Path(os.path.relpath(path, primitive_file.parent)).as_posix()


def _scalar(text: str) -> str:
    """``text`` as a YAML scalar: plain when it reads back as itself, else double-quoted."""
    try:
        if yaml.safe_load(text) == text and "#" not in text and ": " not in text:
            return text
    except yaml.YAMLError:
        pass
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _edit(text: str, movement: YNode, values: dict[str, str], examples: bool = False) -> str:
    """``text`` with the movement's entries ``values`` set (replaced or inserted).

    ``demos`` is refused unless ``examples``: a movement generalized from examples is
    not one demonstration.
    """
    entries = movement.mapping()
    if "demos" in entries and not examples:
        raise entries["demos"].key.error(
            "this movement is generalized from examples (demos:, Ude section 3); learn fits "
            "one demonstration: replace demos and query by demo first")
    edits: list[tuple[int, int, str]] = []     # (start, end, replacement) in the text
    missing = [key for key in values if key not in entries]
    for key, value in values.items():
        if key in entries:
            node = entries[key].node
            edits.append((node.start_mark.index, node.end_mark.index, _scalar(value)))
    if missing:
        # after the value of the first source entry present (the movement has one)
        anchor = next(entries[k] for k in ("demo", "dmp", "query") if k in entries)
        end = anchor.node.end_mark.index
        if movement.node.flow_style:
            insert = "".join(f", {k}: {_scalar(values[k])}" for k in missing)
            edits.append((end, end, insert))
        else:
            indent = " " * (anchor.key.node.start_mark.column)
            newline = text.find("\n", end)
            at = len(text) if newline < 0 else newline + 1
            lead = "\n" if newline < 0 else ""
            insert = lead + "".join(f"{indent}{k}: {_scalar(values[k])}\n" for k in missing)
            edits.append((at, at, insert))
    for start, end, replacement in sorted(edits, reverse=True):
        text = text[:start] + replacement + text[end:]
    return text


def _check(edited: Path, library: Library, variant: str | None, demo: Path | None,
           dmp: Path) -> None:
    """The edited file reads back as a primitive whose movement names ``demo`` (None:
    examples) and ``dmp``."""
    primitive = read_primitive(edited, library.vocabulary)
    movements = [v.movement for v in primitive.variants if variant in (None, v.name)]
    if not any(m.demo == demo and m.dmp == dmp for m in movements):
        raise RuntimeError(f"learn: the edited {edited.name} does not name {dmp.name}")
