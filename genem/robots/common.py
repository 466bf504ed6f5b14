"""Skills and vocabularies that both embodiments share (perception, base motion, sounds)."""

from __future__ import annotations

import math

from genem.robots.description import Param, Skill

COLORS: dict[str, tuple[float, float, float]] = {
    "red": (1.0, 0.0, 0.0),
    "green": (0.0, 1.0, 0.0),
    "blue": (0.0, 0.3, 1.0),
    "yellow": (1.0, 0.85, 0.0),
    "orange": (1.0, 0.45, 0.0),
    "purple": (0.6, 0.0, 1.0),
    "pink": (1.0, 0.4, 0.7),
    "cyan": (0.0, 0.9, 0.9),
    "white": (1.0, 1.0, 1.0),
}
LIGHT_PATTERNS = ["solid", "blink", "pulse", "wave", "off"]
SOUNDS = ["beep", "chime", "happy", "sad", "confused", "alert"]
SOUND_DURATION_S = {"beep": 0.3, "chime": 0.8, "happy": 1.0, "sad": 1.2, "confused": 1.0, "alert": 0.6}

# Everyday words for the skill groups, shared by both robots (feedback names a group in words like these).
GROUP_WORDS = {
    "head": "head look gaze eyes nod tilt turn glance",
    "base": "drive move wheels base turn go approach come",
    "body": "body pose bow crouch lean stand sit lie",
    "gesture": "leg paw wave raise gesture",
    "light": "light lights strip led leds blink flash colour color glow",
    "speech": "speak speech talk say words voice silent quiet",
    "sound": "sound sounds beep chime noise audio",
    "perception": "listen watch wait perceive",
}

PERSON_FIELDS = {
    "id": "str, e.g. 'p1'",
    "x": "float, m, world frame",
    "y": "float, m, world frame",
    "distance": "float, m, from the robot's centre",
    "bearing": "float, rad, direction of the person relative to the robot's heading (+ is to the left)",
    "facing_robot": "bool, the person is looking towards the robot",
    "walking": "bool, the person is moving",
    "waving": "bool, the person is waving",
    "speaking": "bool, the person is talking right now",
    "last_said": "str, the last thing the person said ('' if nothing yet)",
}


def _speed(default: float, hi: float, doc: str = "Speed.", unit: str = "m/s") -> Param:
    return Param(name="speed", type="float", unit=unit, min=0.05, max=hi, default=default, doc=doc)


def person_param(doc: str = "The person, as returned by perception.") -> Param:
    return Param(name="person", type="person", required=True, doc=doc)


def perception_skills() -> list[Skill]:
    return [
        Skill(name="get_people", group="perception", returns="list[Person]",
              doc="Return every person the robot perceives, nearest first."),
        Skill(name="nearest_person", group="perception", returns="Person | None",
              doc="Return the nearest person, or None if nobody is around."),
        Skill(name="wait_for_person", group="perception", returns="Person | None",
              doc="Wait until a person is within max_distance and return them, or None after timeout.",
              params=[Param(name="max_distance", type="float", unit="m", min=0.3, max=20.0, default=3.0,
                            doc="How close the person must come."),
                      Param(name="timeout", type="float", unit="s", min=0.0, max=60.0, default=10.0,
                            doc="Longest time to wait.")]),
        Skill(name="listen", group="perception", returns="str",
              doc="Wait for the next thing a person says and return it, or '' after timeout.",
              params=[Param(name="timeout", type="float", unit="s", min=0.0, max=60.0, default=5.0,
                            doc="Longest time to wait.")]),
        Skill(name="wait", group="perception",
              doc="Do nothing for a while (background activities such as lights keep playing).",
              params=[Param(name="seconds", type="float", unit="s", min=0.0, max=30.0, required=True,
                            doc="How long to wait.")]),
    ]


def base_skills(max_lin: float, max_ang: float) -> list[Skill]:
    ang_speed = _speed(min(1.0, max_ang), max_ang, "Turning speed.", "rad/s")
    lin_speed = _speed(min(0.5, max_lin), max_lin, "Driving speed.")
    return [
        Skill(name="rotate", group="base", doc="Turn the base in place by an angle (+ is to the left).",
              params=[Param(name="angle", type="float", unit="rad", min=-2 * math.pi, max=2 * math.pi,
                            required=True, doc="Relative turn."), ang_speed]),
        Skill(name="face_person", group="base", doc="Turn the base in place until it faces the person.",
              params=[person_param(), ang_speed]),
        Skill(name="face_heading", group="base",
              doc="Turn the base in place to a heading in the world frame (0 is the way it faced at the start, "
                  "+ is to the left).",
              params=[Param(name="heading", type="float", unit="rad", min=-2 * math.pi, max=2 * math.pi,
                            required=True, doc="World heading."), ang_speed]),
        Skill(name="face_point", group="base",
              doc="Turn the base in place to face a point in the world frame (the start spot is x=0, y=0).",
              params=[Param(name="x", type="float", unit="m", min=-20.0, max=20.0, required=True, doc="Point x."),
                      Param(name="y", type="float", unit="m", min=-20.0, max=20.0, required=True, doc="Point y."),
                      ang_speed]),
        Skill(name="navigate_to", group="base",
              doc="Turn towards a point in the world frame and drive there (stops short of people).",
              params=[Param(name="x", type="float", unit="m", min=-20.0, max=20.0, required=True, doc="Target x."),
                      Param(name="y", type="float", unit="m", min=-20.0, max=20.0, required=True, doc="Target y."),
                      lin_speed]),
        Skill(name="navigate_to_person", group="base",
              doc="Drive towards the person, following them if they move, and stop at the given distance "
                  "facing them. Gives up after timeout.",
              params=[person_param(),
                      Param(name="distance", type="float", unit="m", min=0.5, max=5.0, default=1.0,
                            doc="Distance to keep from the person."),
                      lin_speed,
                      Param(name="timeout", type="float", unit="s", min=0.5, max=60.0, default=10.0,
                            doc="Longest time to keep going.")]),
    ]


def sound_skill() -> Skill:
    return Skill(name="play_sound", group="sound", blocking=False,
                 doc="Play a short non-verbal sound.",
                 params=[Param(name="sound", type="choice", choices=SOUNDS, required=True, doc="Which sound.")])


def light_params() -> list[Param]:
    return [
        Param(name="color", type="choice", choices=list(COLORS), required=True, doc="Colour."),
        Param(name="pattern", type="choice", choices=LIGHT_PATTERNS, default="solid",
              doc="solid, blink (on/off at 2 Hz), pulse (smooth 1 Hz), wave (running along the strip), off."),
        Param(name="brightness", type="float", min=0.0, max=1.0, default=1.0, doc="Brightness."),
        Param(name="duration", type="float", unit="s", min=0.0, max=30.0, default=0.0,
              doc="How long before the light turns off; 0 keeps it on."),
    ]
