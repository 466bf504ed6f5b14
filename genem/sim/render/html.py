"""A self-contained HTML replay: the trajectory embedded as JSON, drawn top-down on a canvas by inline JS."""

from __future__ import annotations

import json
from pathlib import Path

from genem.robots import ROBOTS, load_robot
from genem.sim.render.scene import MIN_SOUND_S, PERSON_LINE_S, hex_colour, person_colour, walls_of
from genem.sim.trajectory import Trajectory

TEMPLATE = Path(__file__).with_name("replay_template.html")
PLACEHOLDER = "__GENEM_TRAJECTORY__"
# Inside <script> the HTML parser ends the element at any "</script", whatever JSON thinks; these escapes
# keep every such sequence (and "<!--") out of the page while JSON.parse still reads the same text.
_SCRIPT_SAFE = str.maketrans({"<": "\\u003c", ">": "\\u003e", "&": "\\u0026",
                              "\u2028": "\\u2028", "\u2029": "\\u2029"})


def embeddable_json(data: object) -> str:
    return json.dumps(data, separators=(",", ":"), ensure_ascii=False).translate(_SCRIPT_SAFE)


def replay_data(traj: Trajectory) -> dict:
    """What the replay page reads: the trajectory plus walls, joint ranges and colours to draw it with."""
    robot = load_robot(traj.robot) if traj.robot in ROBOTS else None
    joints = [{"name": j.name, "unit": j.unit, "min": j.min, "max": j.max, "doc": j.doc}
              for j in (robot.joints if robot else [])]
    return {"trajectory": traj.to_dict(),
            "walls": [[w.x0, w.y0, w.x1, w.y1] for w in walls_of(traj)],
            "joints": joints,
            "radius": robot.radius if robot else 0.3,
            "people_colours": {pid: hex_colour(person_colour(i)) for i, pid in enumerate(traj.people)},
            "person_line_s": PERSON_LINE_S, "min_sound_s": MIN_SOUND_S}


def write_html(traj: Trajectory, path: Path) -> None:
    template = TEMPLATE.read_text(encoding="utf-8")
    head, sep, tail = template.partition(PLACEHOLDER)
    if not sep:
        raise RuntimeError(f"{TEMPLATE} lost its {PLACEHOLDER} placeholder")
    Path(path).write_text(head + embeddable_json(replay_data(traj)) + tail, encoding="utf-8")
