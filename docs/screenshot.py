"""Picture a recording as the Rerun viewer shows it, at a chosen simulated time.

    oacplan run domains/water_serving.yaml --rerun ws.rrd
    python docs/screenshot.py ws.rrd docs/inspect_a_run.png --time 12.5

The viewer runs headless (no window; a Vulkan driver is needed, on a machine without a
GPU Mesa's software one: Debian's ``mesa-vulkan-drivers``), opens the recording, pauses
at ``--time`` on its ``sim_time`` timeline and saves what it paints.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import rerun as rr

from oacplan.viz.layout import TIMELINE
from oacplan.viz.sdk import viewer_executable


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("recording", type=Path)
    parser.add_argument("picture", type=Path)
    parser.add_argument("--time", type=float, default=0.0, help="simulated s")
    parser.add_argument("--size", default="1600x900", help="window size, WIDTHxHEIGHT")
    parser.add_argument("--port", type=int, default=9877)
    parser.add_argument("--settle", type=float, default=20.0,
                        help="s to let the viewer load and paint before the picture")
    args = parser.parse_args()
    viewer = rr.Viewer.spawn(headless=True, port=args.port, hide_welcome_screen=True,
                             executable_path=viewer_executable(),
                             extra_args=["--window-size", args.size])
    try:
        viewer.open(str(args.recording.resolve()))
        time.sleep(args.settle)
        viewer.set_time(TIMELINE, duration=args.time, play_state="paused")
        time.sleep(args.settle / 4)
        viewer.save_screenshot(str(args.picture.resolve()))
    finally:
        viewer.quit()
    print(f"wrote {args.picture}")


if __name__ == "__main__":
    main()
