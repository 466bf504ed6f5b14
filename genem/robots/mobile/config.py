"""The mobile robot of the paper: pan/tilt head, differential base, light strip, speech and sounds."""

from __future__ import annotations

from genem.robots.common import (PERSON_FIELDS, GROUP_WORDS, base_skills, light_params, perception_skills, person_param,
                                 sound_skill)
from genem.robots.description import BodySignals, Joint, Param, RobotDescription, Skill

MAX_LIN = 0.8  # m/s
MAX_ANG = 1.5  # rad/s
HEAD_SPEED_MAX = 3.0  # rad/s
SLEEP_TILT = 0.7  # rad: the head hangs down, asleep


def _head_speed() -> Param:
    return Param(name="speed", type="float", unit="rad/s", min=0.1, max=HEAD_SPEED_MAX, default=1.5,
                 doc="Head speed.")


DESCRIPTION = RobotDescription(
    name="mobile",
    title="Mobile robot",
    summary=("A wheeled robot with a head that pans and tilts, a light strip on its head, a speaker for speech "
             "and sounds, and people perception. It starts at x=0, y=0 facing +x."),
    joints=[
        Joint(name="head_pan", unit="rad", min=-2.6, max=2.6, max_velocity=HEAD_SPEED_MAX,
              doc="+ turns the head to the left"),
        Joint(name="head_tilt", unit="rad", min=-0.6, max=0.8, max_velocity=HEAD_SPEED_MAX,
              doc="+ tilts the head down (towards the floor)"),
    ],
    max_linear_speed=MAX_LIN,
    max_angular_speed=MAX_ANG,
    radius=0.3,
    person_fields=PERSON_FIELDS,
    group_words=GROUP_WORDS,
    poses={"asleep": {"head_pan": 0.0, "head_tilt": SLEEP_TILT}},
    signals=BodySignals(nod="head_tilt", gaze=["head_pan"], posture="head"),
    skills=[
        Skill(name="pan_head", group="head", doc="Turn the head left or right to an absolute angle (+ is left, 0 is straight ahead).",
              params=[Param(name="angle", type="float", unit="rad", min=-2.6, max=2.6, required=True,
                            doc="Absolute pan angle."), _head_speed()]),
        Skill(name="tilt_head", group="head", doc="Tilt the head to an absolute angle (+ is down, 0 is level). Down then up again is a nod.",
              params=[Param(name="angle", type="float", unit="rad", min=-0.6, max=0.8, required=True,
                            doc="Absolute tilt angle."), _head_speed()]),
        Skill(name="look_at_person", group="head", doc="Turn the head to look at the person's face (eye contact); the base does not move.",
              params=[person_param(), _head_speed()]),
        Skill(name="look_forward", group="head", doc="Bring the head back to straight ahead and level.",
              params=[_head_speed()]),
        Skill(name="move_forward", group="base", doc="Drive straight ahead by a distance (negative drives backwards).",
              params=[Param(name="distance", type="float", unit="m", min=-5.0, max=5.0, required=True,
                            doc="Signed distance."),
                      Param(name="speed", type="float", unit="m/s", min=0.05, max=MAX_LIN, default=0.5,
                            doc="Driving speed.")]),
        *base_skills(MAX_LIN, MAX_ANG),
        Skill(name="set_light", group="light", blocking=False, doc="Light the head's light strip.",
              params=light_params()),
        Skill(name="lights_off", group="light", blocking=False, doc="Turn the light strip off."),
        Skill(name="say", group="speech", doc="Say something out loud.",
              params=[Param(name="text", type="str", required=True, max_length=200, doc="What to say."),
                      Param(name="wait", type="bool", default=True,
                            doc="Block until finished speaking; False speaks while the next calls run.")]),
        sound_skill(),
        *perception_skills(),
    ],
)
