"""What a recording draws once: the table, the named places, each object's shape in its
own frame and each arm link's collision mesh in its link's frame.

The shapes are static; what moves is each entity's transform (:mod:`.world_state`).
An object's frame is the centre of its bottom face (:meth:`oacplan.world.World.pose`),
so a shape stands on it: a cylinder's centre is half its height up.
"""

from __future__ import annotations

import numpy as np

from oacplan.viz import layout
from oacplan.viz.recording import Recording


def rgba(colour) -> tuple[int, int, int, int]:
    """An RGBA colour with components in [0, 1] as 0-255 integers."""
    values = [float(c) for c in colour] + [1.0] * (4 - len(colour))
    return tuple(int(round(255 * min(max(c, 0.0), 1.0))) for c in values[:4])  # type: ignore[return-value]


def shape(rr, kind: str, size, colour, label: str):
    """The archetype of a shape standing on its frame's origin: ``kind`` is a body's
    shape (``container``, ``cylinder``, ``sphere``, ``box``), ``size`` its dimensions (m)."""
    if kind in ("container", "cylinder"):
        diameter, height = float(size[0]), float(size[-1])
        # a container is drawn as its wire cage: the water inside stays in view
        fill = rr.components.FillMode.MajorWireframe if kind == "container" else \
            rr.components.FillMode.Solid
        return rr.Cylinders3D(lengths=[height], radii=[diameter / 2.0],
                              centers=[[0.0, 0.0, height / 2.0]], colors=[colour],
                              fill_mode=fill, labels=[label])
    if kind == "sphere":
        radius = float(size[0]) / 2.0
        return rr.Ellipsoids3D(half_sizes=[[radius] * 3], centers=[[0.0, 0.0, radius]],
                               colors=[colour], fill_mode=rr.components.FillMode.Solid,
                               labels=[label])
    half = [float(s) / 2.0 for s in size]
    return rr.Boxes3D(half_sizes=[half], centers=[[0.0, 0.0, half[2]]], colors=[colour],
                      fill_mode=rr.components.FillMode.Solid, labels=[label])


def log_table(recording: Recording, size, centre) -> None:
    """The table: a box whose top face is z = 0."""
    rr = recording.rr
    recording.log(None, layout.TABLE, rr.Boxes3D(
        half_sizes=[[size[0] / 2.0, size[1] / 2.0, size[2] / 2.0]],
        centers=[[centre[0], centre[1], -size[2] / 2.0]], colors=[layout.TABLE_COLOUR],
        fill_mode=rr.components.FillMode.Solid))


def log_places(recording: Recording, places: dict) -> None:
    """Named places (name -> (centre (3,), radius)) as rings on the table."""
    rr = recording.rr
    if not places:
        return
    angles = np.linspace(0.0, 2.0 * np.pi, 25)
    rings = [np.column_stack([c[0] + r * np.cos(angles), c[1] + r * np.sin(angles),
                              np.full(angles.shape, c[2] + 0.001)])
             for c, r in places.values()]
    recording.log(None, layout.PLACES, rr.LineStrips3D(
        rings, radii=0.0015, colors=[(90, 90, 90, 255)], labels=list(places),
        show_labels=False))


def vertex_normals(vertices: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Unit normals (V, 3) of a convex mesh's vertices: the area-weighted normals of the
    faces around each, each face's turned outwards (away from the centroid), whatever
    its winding."""
    a, b, c = (vertices[triangles[:, k]] for k in range(3))
    faces = np.cross(b - a, c - a)
    outward = np.sign(np.sum(faces * ((a + b + c) / 3.0 - vertices.mean(axis=0)), axis=1))
    faces *= np.where(outward == 0, 1.0, outward)[:, None]
    normals = np.zeros_like(vertices)
    for k in range(3):
        np.add.at(normals, triangles[:, k], faces)
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    return normals / np.where(length > 0, length, 1.0)


def log_world(recording: Recording, world) -> list:
    """Table, places, objects' shapes and the arm's link meshes of a built world; the
    arm's links drawn (:class:`~oacplan.world.arm_geometry.LinkMesh`, their poses are
    sampled by :mod:`.world_state`)."""
    from oacplan.world.arm_geometry import link_meshes

    rr = recording.rr
    log_table(recording, world.layout.table_size, world.layout.table_center)
    log_places(recording, {name: (loc.position, loc.radius)
                           for name, loc in world.layout.locations.items()})
    for name, body in world.bodies.items():
        recording.log(None, layout.object_entity(name),
                      shape(rr, body.shape, body.size, rgba(body.colour), name))
    meshes = link_meshes(world.arm)
    for mesh in meshes:
        recording.log(None, layout.link_entity(mesh.name), rr.Mesh3D(
            vertex_positions=mesh.vertices, triangle_indices=mesh.triangles,
            vertex_normals=vertex_normals(mesh.vertices, mesh.triangles),
            albedo_factor=layout.ARM_COLOUR))
    return meshes
