"""A Spot-like quadruped: body pose, stand/sit/lie down, walking, front-leg gestures, body LEDs, sounds."""

from __future__ import annotations

from genem.robots.common import PERSON_FIELDS, GROUP_WORDS, base_skills, light_params, perception_skills, sound_skill
from genem.robots.description import BodySignals, Joint, Param, RobotDescription, Skill

MAX_LIN = 1.0  # m/s
MAX_ANG = 1.2  # rad/s
STAND_HEIGHT = 0.5  # m
SIT_HEIGHT = 0.3
LIE_HEIGHT = 0.15


def _leg() -> Param:
    return Param(name="leg", type="choice", choices=["left", "right"], default="right", doc="Which front leg.")


def _speed_scale() -> Param:
    return Param(name="speed_scale", type="float", min=0.1, max=1.0, default=0.6,
                 doc="Fraction of the body's maximum joint speed.")


DESCRIPTION = RobotDescription(
    name="quadruped",
    title="Quadruped robot (Spot-like)",
    summary=("A four-legged robot that can change its body pose, stand, sit, lie down, walk, strafe, raise and "
             "wave a front leg, light its body LEDs and play sounds; it cannot speak. It has people perception. "
             "It starts standing at x=0, y=0 facing +x."),
    joints=[
        Joint(name="body_height", unit="m", min=LIE_HEIGHT, max=0.6, max_velocity=0.3, rest=STAND_HEIGHT,
              doc="height of the body above the floor"),
        Joint(name="body_pitch", unit="rad", min=-0.4, max=0.4, max_velocity=1.0, doc="+ tips the nose down"),
        Joint(name="body_roll", unit="rad", min=-0.4, max=0.4, max_velocity=1.0, doc="+ leans to the right"),
        Joint(name="body_yaw", unit="rad", min=-0.5, max=0.5, max_velocity=1.0, doc="+ twists to the left"),
        Joint(name="leg_fl_lift", unit="m", min=0.0, max=0.35, max_velocity=1.0, doc="front-left foot lift"),
        Joint(name="leg_fr_lift", unit="m", min=0.0, max=0.35, max_velocity=1.0, doc="front-right foot lift"),
    ],
    max_linear_speed=MAX_LIN,
    max_angular_speed=MAX_ANG,
    radius=0.45,
    person_fields=PERSON_FIELDS,
    group_words=GROUP_WORDS,
    poses={"asleep": {"body_height": LIE_HEIGHT, "body_pitch": 0.0, "body_roll": 0.0, "body_yaw": 0.0,
                      "leg_fl_lift": 0.0, "leg_fr_lift": 0.0}},  # lying down flat on the floor
    signals=BodySignals(nod="body_pitch", gaze=["body_yaw"], posture="body", height="body_height",
                        legs=["leg_fl_lift", "leg_fr_lift"]),
    skills=[
        Skill(name="set_body_pose", group="body",
              doc="Move the body to a pose while the feet stay put: height offset from standing, pitch (+ nose down), roll (+ right), yaw (+ left).",
              params=[Param(name="height", type="float", unit="m", min=-0.35, max=0.1, default=0.0,
                            doc="Offset from the standing height (0.5 m)."),
                      Param(name="pitch", type="float", unit="rad", min=-0.4, max=0.4, default=0.0, doc="Pitch."),
                      Param(name="roll", type="float", unit="rad", min=-0.4, max=0.4, default=0.0, doc="Roll."),
                      Param(name="yaw", type="float", unit="rad", min=-0.5, max=0.5, default=0.0, doc="Yaw."),
                      _speed_scale()]),
        Skill(name="stand", group="body", doc="Stand up to the normal height with a level body.", params=[_speed_scale()]),
        Skill(name="sit", group="body", doc="Sit down (body low, tipped back).", params=[_speed_scale()]),
        Skill(name="lie_down", group="body", doc="Lie down flat on the floor.", params=[_speed_scale()]),
        Skill(name="walk", group="base", doc="Walk straight ahead by a distance (negative walks backwards).",
              params=[Param(name="distance", type="float", unit="m", min=-5.0, max=5.0, required=True,
                            doc="Signed distance."),
                      Param(name="speed", type="float", unit="m/s", min=0.05, max=MAX_LIN, default=0.5,
                            doc="Walking speed.")]),
        Skill(name="translate", group="base", doc="Step sideways and/or forwards in the body frame without turning.",
              params=[Param(name="forward", type="float", unit="m", min=-3.0, max=3.0, default=0.0, doc="Forward."),
                      Param(name="left", type="float", unit="m", min=-3.0, max=3.0, default=0.0, doc="To the left."),
                      Param(name="speed", type="float", unit="m/s", min=0.05, max=MAX_LIN, default=0.4, doc="Speed.")]),
        *base_skills(MAX_LIN, MAX_ANG),
        Skill(name="raise_front_leg", group="gesture", doc="Lift a front foot off the floor and hold it up.",
              params=[_leg(), Param(name="height", type="float", unit="m", min=0.05, max=0.35, default=0.25,
                                    doc="Foot lift.")]),
        Skill(name="lower_front_leg", group="gesture", doc="Put a raised front foot back down.", params=[_leg()]),
        Skill(name="wave_front_leg", group="gesture", doc="Wave a front leg up and down, like waving hello.",
              params=[_leg(), Param(name="times", type="int", min=1, max=10, default=3, doc="Number of waves (times the paw comes up).")]),
        Skill(name="set_leds", group="light", blocking=False, doc="Light the body LEDs.", params=light_params()),
        Skill(name="leds_off", group="light", blocking=False, doc="Turn the body LEDs off."),
        sound_skill(),
        *perception_skills(),
    ],
)
