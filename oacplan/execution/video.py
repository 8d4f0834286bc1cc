"""Video of a run: an offscreen camera rendered every few ticks, written as GIF or MP4.

The world draws each frame without a window (:meth:`oacplan.world.World.render`).
``.gif`` is written with Pillow (matplotlib's dependency); ``.mp4`` with matplotlib's
ffmpeg writer when ffmpeg is installed (an :class:`InputError` otherwise, before the run
starts).
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from oacplan.errors import InputError
from oacplan.execution.recorders import TickSample
from oacplan.outputs import check_file, write_whole

FPS = 15
SIZE = (320, 240)
EYE, TARGET = (1.25, -0.65, 0.75), (0.45, 0.0, 0.1)     # m: the table from the front right


def check_video_path(path, inputs=()) -> Path:
    """The video path, or :class:`InputError` if it or its format cannot be written
    (:func:`oacplan.outputs.check_file`; ``inputs``: files it must not replace)."""
    path = check_file(path, "--video", inputs, suffixes=(".gif", ".mp4"))
    if path.suffix.lower() == ".mp4" and shutil.which("ffmpeg") is None:
        raise InputError("writing .mp4 needs ffmpeg, which is not installed; use .gif",
                         field="--video")
    return path


class VideoRecorder:
    """Grabs frames from a world and writes them when closed."""

    def __init__(self, world, path, fps: int = FPS):
        self.path = Path(path)
        self.world = world
        self.every = max(1, int(round(1.0 / (fps * world.dt))))
        self.fps = fps
        self.frames: list[np.ndarray] = []
        self.count = 0

    def tick(self, sample: TickSample) -> None:
        """A frame every few physics steps (the sample is not needed: the world is drawn)."""
        self.count += 1
        if self.count % self.every:
            return
        self.frames.append(self.world.render(SIZE, EYE, TARGET))

    def close(self) -> None:
        """Write the frames (whole, or not at all: :func:`oacplan.outputs.write_whole`)."""
        if self.frames:
            write_whole(self.path, self._write_gif if self.path.suffix.lower() == ".gif"
                        else self._write_mp4)
        self.frames = []

    def _write_gif(self, path: Path) -> None:
        from PIL import Image
        images = [Image.fromarray(f) for f in self.frames]
        images[0].save(path, format="GIF", save_all=True, append_images=images[1:],
                       duration=int(1000 / self.fps), loop=0)

    def _write_mp4(self, path: Path) -> None:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.animation as animation
        import matplotlib.pyplot as plt
        figure = plt.figure(figsize=(SIZE[0] / 100, SIZE[1] / 100), dpi=100)
        axis = figure.add_axes((0, 0, 1, 1))
        axis.axis("off")
        image = axis.imshow(self.frames[0])
        writer = animation.FFMpegWriter(fps=self.fps)
        with writer.saving(figure, str(path), dpi=100):
            for frame in self.frames:
                image.set_data(frame)
                writer.grab_frame()
        plt.close(figure)
