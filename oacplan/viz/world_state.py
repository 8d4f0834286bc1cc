"""The moving world, sampled: each arm link's pose, each object's pose, the water.

Read from the world itself (:meth:`~oacplan.world.arm.Panda.link_poses`,
:meth:`~oacplan.world.World.pose`, :meth:`~oacplan.world.World.particle_positions`) --
exact poses, not perception's -- at a fixed rate of simulated time.
"""

from __future__ import annotations

from oacplan.oac.kinds import read_kind
from oacplan.viz import layout
from oacplan.viz.recording import Recording
from oacplan.viz.scene import rgba
from oacplan.viz.tracks import Track, points, transforms


class WorldSampler:
    """Samples a world's moving parts into tracks.

    Parameters
    ----------
    recording : Recording
    world : World
    meshes : list of LinkMesh
        The arm links drawn (:func:`oacplan.viz.scene.log_world`).
    """

    def __init__(self, recording: Recording, world, meshes: list):
        self.world = world
        rr = recording.rr
        base = [m for m in meshes if m.link < 0]          # fixed: placed once
        if base:
            p, q = world.arm.link_poses([base[0].link])
            recording.log(None, layout.link_entity(base[0].name), rr.Transform3D(
                translation=p[0], quaternion=rr.Quaternion(xyzw=q[0, [1, 2, 3, 0]])))
        moving = [m for m in meshes if m.link >= 0]
        self.links = [m.link for m in moving]
        self.link_tracks = [Track(layout.link_entity(m.name), transforms) for m in moving]
        self.object_tracks = {name: Track(layout.object_entity(name), transforms)
                              for name in world.bodies}
        self.water = Track(layout.WATER, points) if world.particles else None
        self.time = float("-inf")          # of the last sample
        if self.water is not None:
            kind = read_kind("water", world.layout.objects_dir)
            recording.log(None, layout.WATER, rr.Points3D.from_fields(
                radii=[kind.size[0] / 2.0], colors=[rgba(kind.colour)]))

    @property
    def tracks(self) -> list[Track]:
        water = [self.water] if self.water is not None else []
        return [*self.link_tracks, *self.object_tracks.values(), *water]

    def sample(self) -> None:
        """The world's state now, at its simulated time."""
        world, t = self.world, self.world.time
        self.time = t
        positions, quaternions = world.arm.link_poses(self.links)
        for track, p, q in zip(self.link_tracks, positions, quaternions, strict=True):
            track.add(t, (p, q))
        for name, track in self.object_tracks.items():
            pose = world.pose(name)
            track.add(t, (pose.position, pose.orientation))
        if self.water is not None:
            self.water.add(t, world.particle_positions())
