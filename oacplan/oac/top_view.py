"""The top view of a task before it runs (``oacplan describe TASK --plot DIR``).

The table, the robot's base, the arm's reach (``geometry.arm_reach``: the places whose
centre lies between the two dashed circles are reachable), every place with its radius
(green when reachable, red when not), the pour reach around each object that contains
water (dotted: the places a pourer lifted there can pour into have their centre inside),
and the objects' footprints in their colours, as the simulator would build them
(:mod:`oacplan.world.placement`, no simulator started).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from oacplan.oac.description import places
from oacplan.oac.task import Task
from oacplan.outputs import make_folder, write_whole

FILE = "top_view.png"


def draw(task: Task, axes: Any) -> dict[str, Any]:
    """Draw the top view of ``task`` into matplotlib ``axes``; returns the patch of each
    object and place by name (a place that is an object is drawn as the object)."""
    from matplotlib.patches import Circle, Rectangle

    from oacplan.world.placement import check_objects, object_specs

    scene, geometry = task.scene, task.library.geometry
    table = scene.table
    axes.add_patch(Rectangle((table.center[0] - table.size[0] / 2,
                              table.center[1] - table.size[1] / 2), table.size[0],
                             table.size[1], facecolor="#e8dcc8", edgecolor="#a08c6c"))
    axes.add_patch(Circle((0.0, 0.0), scene.base_radius, facecolor="0.35"))
    axes.annotate("robot", (0.0, 0.0), color="white", ha="center", va="center", fontsize=7)
    if geometry.arm_reach is not None:
        for radius in geometry.arm_reach:
            axes.add_patch(Circle((0.0, 0.0), radius, fill=False, linestyle="--",
                                  edgecolor="0.5"))
    patches: dict[str, Any] = {}
    for place in places(task):
        if place.radius is None:
            continue
        colour = "tab:green" if place.reachable else "tab:red"
        patches[place.name] = axes.add_patch(Circle(place.xy, place.radius, fill=False,
                                                    edgecolor=colour, linestyle=":"))
        axes.annotate(place.name, (place.xy[0], place.xy[1] - place.radius), fontsize=6,
                      ha="center", va="top", color=colour)
    placed = check_objects(object_specs(task.objects, scene), scene)
    for item in placed:
        name = item.spec.name
        x, y = item.xy
        patch: Any
        if item.kind.shape == "box":
            width, depth = item.size[0], item.size[1]
            patch = Rectangle((x - width / 2, y - depth / 2), width, depth,
                              angle=math.degrees(item.spec.yaw),
                              rotation_point="center", facecolor=item.colour[:3],
                              edgecolor="black", linewidth=0.5)
        else:
            patch = Circle((x, y), item.radius, facecolor=item.colour[:3],
                           edgecolor="black", linewidth=0.5)
        patches[name] = axes.add_patch(patch)
        axes.annotate(name, (x, y + item.radius), fontsize=7, ha="center", va="bottom")
        if geometry.pour_reach is not None and "contains" in task.objects[name].properties:
            axes.add_patch(Circle((x, y), geometry.pour_reach, fill=False, linestyle=":",
                                  edgecolor="tab:blue"))
    axes.set(xlabel="x (m)", ylabel="y (m)", aspect="equal",
             title=f"{task.name}: top view (base frame)")
    axes.autoscale_view()
    return patches


def write_top_view(task: Task, folder: str | Path) -> Path:
    """Write ``FOLDER/top_view.png`` whole (:func:`oacplan.outputs.write_whole`)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folder = make_folder(folder)
    figure, axes = plt.subplots(figsize=(7, 7))
    try:
        draw(task, axes)
        figure.tight_layout()
        return write_whole(folder / FILE,
                           lambda temporary: figure.savefig(temporary, format="png", dpi=100))
    finally:
        plt.close(figure)
