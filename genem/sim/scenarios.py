"""Scenarios are data: where the people are, what they do, and the walls. The robot starts at (0, 0) facing +x.

The built-in ones are TOML files in ``genem/sim/scenario_files/``; ``--scenario my_room.toml`` loads a user's own
in the same format, validated with errors that name the file and line::

    name = "my_room"
    summary = "A visitor comes in, says hello and waits."
    robot_pose = "asleep"            # optional: a named start pose of the robot

    [[wall]]
    from = [-1.0, -1.0]
    to = [8.0, -1.0]

    [[person]]
    id = "p1"
    at = [4.0, 2.0]                  # metres, world frame
    facing = "robot"                 # or yaw = 1.57 (rad) or yaw_deg = 90
    script = [
        {walk = [1.5, 0.3], speed = 0.8},   # speed optional (m/s)
        {face_robot = true},
        {say = "Hello!"},
        {stand = 3.0},                      # seconds
        {wave = 2.0},                       # seconds
        {turn = 1.57},                      # to this yaw (rad)
        {until = 8.0},                      # hold still until this simulated time
        {await_signal = {within = 3.0, timeout = 30.0}},   # until the robot signals nearby
    ]
"""

from __future__ import annotations

import math
import re
import tomllib
from importlib import resources
from pathlib import Path

from genem.sim.world import (WALK_SPEED, AwaitSignal, FaceRobot, PersonSpec, Say, Scenario, Stand, Turn, Until,
                             Walk, Wall, Wave)

ACTIONS = ("walk", "stand", "face_robot", "turn", "wave", "say", "until", "await_signal")
LIMIT_M = 50.0  # people and walls stay within this many metres of the robot
MAX_PEOPLE = 10
MAX_STEPS = 200


class ScenarioError(ValueError):
    """A scenario file that cannot be used; the message names the file, the line and what was wrong."""


def _line_of(text: str, pattern: str, nth: int = 0) -> int | None:
    hits = [text.count("\n", 0, m.start()) + 1 for m in re.finditer(pattern, text, re.MULTILINE)]
    return hits[nth] if nth < len(hits) else None


def _number(value, where: str, lo: float = -LIMIT_M, hi: float = LIMIT_M) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{where} must be a number, not {value!r}")
    if not lo <= value <= hi:
        raise ValueError(f"{where} must be within {lo:g}..{hi:g}, not {value!r}")
    return float(value)


def _point(value, where: str) -> tuple[float, float]:
    if not isinstance(value, list) or len(value) != 2:
        raise ValueError(f"{where} must be [x, y] in metres, not {value!r}")
    return _number(value[0], f"{where} x"), _number(value[1], f"{where} y")


def _action(step, where: str):
    if not isinstance(step, dict) or not step:
        raise ValueError(f"{where} must be a table such as {{stand = 2.0}}, not {step!r}")
    kinds = [k for k in step if k in ACTIONS]
    if len(kinds) != 1:
        raise ValueError(f"{where} must name one action ({', '.join(ACTIONS)}), not {', '.join(step) or 'none'}")
    kind = kinds[0]
    extra = set(step) - {kind} - ({"speed"} if kind == "walk" else set())
    if extra:
        raise ValueError(f"{where}: unknown key {', '.join(sorted(extra))} for {kind}")
    v = step[kind]
    if kind == "walk":
        x, y = _point(v, f"{where} walk")
        return Walk(x, y, _number(step.get("speed", WALK_SPEED), f"{where} speed", 0.05, 3.0))
    if kind == "stand":
        return Stand(_number(v, f"{where} stand (seconds)", 0.0, 600.0))
    if kind == "face_robot":
        if v is not True:
            raise ValueError(f"{where}: face_robot takes true")
        return FaceRobot()
    if kind == "turn":
        return Turn(_number(v, f"{where} turn (rad)", -2 * math.pi, 2 * math.pi))
    if kind == "wave":
        return Wave(_number(v, f"{where} wave (seconds)", 0.1, 60.0))
    if kind == "say":
        if not isinstance(v, str) or not v.strip() or len(v) > 500:
            raise ValueError(f"{where}: say takes the words, 1 to 500 characters")
        return Say(v)
    if kind == "until":
        return Until(_number(v, f"{where} until (seconds)", 0.0, 600.0))
    if not isinstance(v, dict) or set(v) - {"within", "timeout"}:
        raise ValueError(f"{where}: await_signal takes {{within = metres, timeout = seconds}}")
    return AwaitSignal(_number(v.get("within", 3.0), f"{where} within", 0.1, LIMIT_M),
                       _number(v.get("timeout", 30.0), f"{where} timeout", 0.0, 600.0))


def parse_scenario(text: str, source: str) -> Scenario:
    """A scenario from TOML text (``source`` names it in errors)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"{source}: {e}") from None
    known = {"name", "summary", "robot_pose", "wall", "person"}
    unknown = sorted(set(data) - known)
    if unknown:
        line = _line_of(text, rf"^[ \t]*\[*{re.escape(unknown[0])}\b")
        raise ScenarioError(f"{source}{f':{line}' if line else ''}: unknown key {unknown[0]!r}; "
                            f"a scenario has {', '.join(sorted(known))}")
    try:
        name, summary = data.get("name"), data.get("summary", "")
        if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z][\w-]{0,63}", name):
            raise ValueError("name must be a word of letters, digits, _ or - (at most 64)")
        if not isinstance(summary, str):
            raise ValueError("summary must be text")
        pose = data.get("robot_pose")
        if pose is not None and not isinstance(pose, str):
            raise ValueError("robot_pose must be the name of a pose")
    except ValueError as e:
        raise ScenarioError(f"{source}: {e}") from None
    walls = []
    for i, w in enumerate(data.get("wall", [])):
        try:
            if not isinstance(w, dict) or set(w) != {"from", "to"}:
                raise ValueError("a wall has exactly from = [x, y] and to = [x, y]")
            (x0, y0), (x1, y1) = _point(w["from"], "from"), _point(w["to"], "to")
            walls.append(Wall(x0, y0, x1, y1))
        except ValueError as e:
            line = _line_of(text, r"^[ \t]*\[\[wall\]\]", i)
            raise ScenarioError(f"{source}{f':{line}' if line else ''}: wall {i + 1}: {e}") from None
    people = []
    persons = data.get("person", [])
    if len(persons) > MAX_PEOPLE:
        raise ScenarioError(f"{source}: at most {MAX_PEOPLE} people, not {len(persons)}")
    for i, p in enumerate(persons):
        line = _line_of(text, r"^[ \t]*\[\[person\]\]", i)
        where = f"{source}{f':{line}' if line else ''}: person {i + 1}"
        try:
            if not isinstance(p, dict):
                raise ValueError("must be a table")
            extra = set(p) - {"id", "at", "yaw", "yaw_deg", "facing", "script"}
            if extra:
                raise ValueError(f"unknown key {', '.join(sorted(extra))}")
            pid = p.get("id", f"p{i + 1}")
            if not isinstance(pid, str) or not re.fullmatch(r"\w{1,16}", pid):
                raise ValueError("id must be a short word")
            x, y = _point(p.get("at"), "at")
            if "yaw" in p:
                yaw = _number(p["yaw"], "yaw (rad)", -2 * math.pi, 2 * math.pi)
            elif "yaw_deg" in p:
                yaw = math.radians(_number(p["yaw_deg"], "yaw_deg", -360.0, 360.0))
            elif p.get("facing", "robot") == "robot":
                yaw = math.atan2(-y, -x)
            else:
                raise ValueError("facing takes \"robot\" (or give yaw or yaw_deg)")
            script = p.get("script", [])
            if not isinstance(script, list) or len(script) > MAX_STEPS:
                raise ValueError(f"script must be a list of at most {MAX_STEPS} steps")
            steps = [_action(step, f"step {j + 1}") for j, step in enumerate(script)]
        except ValueError as e:
            raise ScenarioError(f"{where}: {e}") from None
        people.append(PersonSpec(pid, x, y, yaw, steps))
    if len({p.id for p in people}) != len(people):
        raise ScenarioError(f"{source}: two people have the same id")
    return Scenario(name, summary, people=people, walls=walls, robot_pose=pose)


def load_scenario_file(path: str | Path) -> Scenario:
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise ScenarioError(f"cannot read the scenario file {path}: {e}") from None
    return parse_scenario(text, str(path))


def _builtin() -> dict[str, Scenario]:
    folder = resources.files("genem.sim").joinpath("scenario_files")
    out = {}
    for f in sorted(folder.iterdir(), key=lambda f: f.name):
        if f.name.endswith(".toml"):
            s = parse_scenario(f.read_text(encoding="utf-8"), f"genem/sim/scenario_files/{f.name}")
            out[s.name] = s
    order = ["empty", "asleep", "walk_by", "stop_by", "wave", "corridor_block", "come_here", "walk_away",
             "talking", "teach"]  # the catalogue's order: the simplest first
    return {n: out[n] for n in sorted(out, key=lambda n: (order.index(n) if n in order else len(order), n))}


SCENARIOS: dict[str, Scenario] = _builtin()


def is_scenario_file(name: str) -> bool:
    return name.lower().endswith(".toml")


def get_scenario(name: str) -> Scenario:
    """A built-in scenario by name, or a user's scenario file (a path ending in .toml)."""
    if is_scenario_file(name):
        return load_scenario_file(name)
    try:
        return SCENARIOS[name]
    except KeyError:
        raise KeyError(f"unknown scenario {name!r}; choose one of: {', '.join(SCENARIOS)} "
                       "(or give a scenario file, NAME.toml)") from None


def check_scenario(name: str) -> None:
    """Raise ScenarioError or KeyError (naming what is wrong) unless ``name`` is a usable scenario."""
    get_scenario(name)


__all__ = ["SCENARIOS", "ScenarioError", "check_scenario", "get_scenario", "load_scenario_file", "parse_scenario"]
