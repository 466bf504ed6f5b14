"""Reachy Mini (Pollen Robotics): an expressive head on a Stewart platform over a turning body, two antennas,
a speaker, a camera and microphones; it does not drive and has no light strip.

Limits follow the robot's SDK (pollen-robotics/reachy_mini, docs/source/SDK/core-concept.md and
kinematics/analytical_kinematics.py): head pitch and roll within +-40 deg, body yaw within +-160 deg, and the head
at most 65 deg of yaw away from the body. Here ``head_yaw`` is that head-to-body yaw, so the 65 deg limit is a
joint limit and where the robot looks is ``body_yaw + head_yaw``; the real-robot player turns it back into the
SDK's world-frame head yaw. The head's height range brackets the SDK's sleep pose (4.4 cm down) and the
documented 2 cm lifts. The SDK publishes no joint speeds; its hardware page names the servos (Stewart platform:
6 x XL330-M288, body: XC330-M288, antennas: 2 x XL330-M077), whose no-load speeds are several times the maximum
velocities below: these are a gentle fraction, so that a behaviour seen in the simulator is one the robot follows.

Antenna channels hold the SDK's own joint angles (0 upright; the SDK folds them to sleep at left +3.05,
right -3.05 rad): on the left antenna + swings it out to the robot's left, on the right one - swings it out to
the right. The antenna skills take angles that are + outwards on both sides and flip the right one's sign.
"""

from __future__ import annotations

import math

from genem.robots.common import GROUP_WORDS, PERSON_FIELDS, perception_skills, person_param, sound_skill
from genem.robots.description import BodySignals, Joint, Param, RobotDescription, Skill

HEAD_TILT_MAX = math.radians(40)  # pitch and roll
HEAD_YAW_MAX = math.radians(65)  # head relative to the body
BODY_YAW_MAX = math.radians(160)
HEAD_Z_MIN, HEAD_Z_MAX = -0.045, 0.03  # m from the rest height
ANTENNA_MAX = 3.05  # rad, the SDK's folded sleep angle
HEAD_SPEED = 3.0  # rad/s
BODY_SPEED = 2.0  # rad/s
ANTENNA_SPEED = 6.0  # rad/s
HEAD_Z_SPEED = 0.1  # m/s
SLEEP = {"head_z": -0.04, "head_pitch": 0.6, "head_roll": 0.0, "head_yaw": 0.0, "body_yaw": 0.0,
         "antenna_left": ANTENNA_MAX, "antenna_right": -ANTENNA_MAX}  # head sunk and bowed, antennas folded down


def _duration(default: float = 0.6) -> Param:
    return Param(name="duration", type="float", unit="s", min=0.05, max=10.0, default=default,
                 doc="How long the move takes (shorter is snappier; the joints' speed limits still apply).")


def _angle(name: str, limit: float, doc: str, default: float | None = 0.0, required: bool = False) -> Param:
    return Param(name=name, type="float", unit="rad", min=-limit, max=limit,
                 default=None if required else default, required=required, doc=doc)


DESCRIPTION = RobotDescription(
    name="reachy_mini",
    title="Reachy Mini (desktop robot head)",
    summary=("A small desktop robot: an expressive head that tilts, nods, turns and rises on a body that turns "
             "in place, two antennas on top of the head, a speaker for speech and sounds, and a camera for people "
             "perception. It cannot drive and has no lights. It sits at x=0, y=0 facing +x."),
    joints=[
        Joint(name="head_z", unit="m", min=HEAD_Z_MIN, max=HEAD_Z_MAX, max_velocity=HEAD_Z_SPEED,
              doc="head height offset from rest (+ up)"),
        Joint(name="head_roll", unit="rad", min=-HEAD_TILT_MAX, max=HEAD_TILT_MAX, max_velocity=HEAD_SPEED,
              doc="+ tilts the head towards its right shoulder"),
        Joint(name="head_pitch", unit="rad", min=-HEAD_TILT_MAX, max=HEAD_TILT_MAX, max_velocity=HEAD_SPEED,
              doc="+ tilts the head down (looks at the table)"),
        Joint(name="head_yaw", unit="rad", min=-HEAD_YAW_MAX, max=HEAD_YAW_MAX, max_velocity=HEAD_SPEED,
              doc="+ turns the head to the left of the body (relative to the body)"),
        Joint(name="body_yaw", unit="rad", min=-BODY_YAW_MAX, max=BODY_YAW_MAX, max_velocity=BODY_SPEED,
              doc="+ turns the body (and the head on it) to the left"),
        Joint(name="antenna_left", unit="rad", min=-ANTENNA_MAX, max=ANTENNA_MAX, max_velocity=ANTENNA_SPEED,
              doc="SDK angle of the left antenna: 0 upright, + swings it out to the robot's left"),
        Joint(name="antenna_right", unit="rad", min=-ANTENNA_MAX, max=ANTENNA_MAX, max_velocity=ANTENNA_SPEED,
              doc="SDK angle of the right antenna: 0 upright, - swings it out to the robot's right"),
    ],
    max_linear_speed=0.0,  # it does not drive
    max_angular_speed=0.0,
    radius=0.1,
    person_fields=PERSON_FIELDS,
    group_words={**GROUP_WORDS, "body": "body turn swivel rotate twist face",
                 "antennas": "antenna antennas ears wiggle perk droop"},
    poses={"asleep": SLEEP},
    signals=BodySignals(nod="head_pitch", gaze=["body_yaw", "head_yaw"], facing=["body_yaw"], posture="head"),
    skills=[
        Skill(name="set_head_pose", group="head",
              doc="Move the head to an absolute pose: roll (+ towards its right shoulder), pitch (+ down), yaw "
                  "(+ left, relative to the body) and height; all parts arrive together.",
              params=[_angle("roll", HEAD_TILT_MAX, "Roll; a roll is the curious head tilt."),
                      _angle("pitch", HEAD_TILT_MAX, "Pitch; down then up again is a nod."),
                      _angle("yaw", HEAD_YAW_MAX, "Yaw relative to the body; left-right-centre is a head shake."),
                      Param(name="z", type="float", unit="m", min=HEAD_Z_MIN, max=HEAD_Z_MAX, default=0.0,
                            doc="Height offset from rest (+ up, - sinks into the body)."),
                      _duration()]),
        Skill(name="tilt_head", group="head",
              doc="Pitch the head to an absolute angle (+ is down, 0 is level), leaving its turn, roll and height "
                  "as they are. Down then up again is a nod.",
              params=[_angle("angle", HEAD_TILT_MAX, "Absolute pitch.", required=True), _duration(0.4)]),
        Skill(name="pan_head", group="head",
              doc="Turn the head left or right to an absolute angle relative to the body (+ is left), leaving its "
                  "pitch, roll and height as they are.",
              params=[_angle("angle", HEAD_YAW_MAX, "Absolute yaw relative to the body.", required=True),
                      _duration(0.4)]),
        Skill(name="roll_head", group="head",
              doc="Tilt the head sideways to an absolute roll (+ towards its right shoulder), the curious or "
                  "puzzled tilt, leaving the rest of its pose as it is.",
              params=[_angle("angle", HEAD_TILT_MAX, "Absolute roll.", required=True), _duration(0.4)]),
        Skill(name="look_at_person", group="head",
              doc="Turn the head (and the body, when the person is far to the side) to look at the person's face.",
              params=[person_param(), _duration()]),
        Skill(name="look_forward", group="head",
              doc="Bring the head and the body back to straight ahead, level, at the rest height.",
              params=[_duration(0.8)]),
        Skill(name="turn_body", group="body",
              doc="Turn the body in place to an absolute angle (+ is left, 0 is straight ahead); the head turns "
                  "with it.",
              params=[_angle("angle", BODY_YAW_MAX, "Absolute body angle.", required=True), _duration(1.0)]),
        Skill(name="set_antennas", group="antennas",
              doc="Move the antennas to absolute angles from upright (+ swings each one outwards, - inwards; "
                  "about +-3 folds them down).",
              params=[_angle("left", ANTENNA_MAX, "Left antenna angle."),
                      _angle("right", ANTENNA_MAX, "Right antenna angle."),
                      _duration(0.4)]),
        Skill(name="wiggle_antennas", group="antennas",
              doc="Wiggle both antennas quickly back and forth around upright, a lively happy or excited gesture.",
              params=[Param(name="times", type="int", min=1, max=10, default=3, doc="Number of wiggles."),
                      Param(name="amplitude", type="float", unit="rad", min=0.1, max=1.2, default=0.5,
                            doc="How far each antenna swings to each side."),
                      Param(name="mirrored", type="bool", default=True,
                            doc="True: the antennas swing in and out together; False: they swing the same way.")]),
        Skill(name="say", group="speech", doc="Say something out loud.",
              params=[Param(name="text", type="str", required=True, max_length=200, doc="What to say."),
                      Param(name="wait", type="bool", default=True,
                            doc="Block until finished speaking; False speaks while the next calls run.")]),
        sound_skill(),
        *perception_skills(),
    ],
)
