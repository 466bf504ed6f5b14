"""The typed description of an embodiment: the single source for its skills and limits.

Everything that talks about a robot's abilities is derived from a :class:`RobotDescription`:
the API listing shown to the code agent, the capability text shown to the procedure agent,
the validator's signatures, the runtime argument checks and the simulator's joint limits.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field, model_validator

ParamType = Literal["float", "int", "bool", "str", "choice", "person"]

_PY_TYPE_NAMES = {"float": "float", "int": "int", "bool": "bool", "str": "str", "choice": "str", "person": "Person"}


class Param(BaseModel):
    """One named, typed parameter of a skill."""

    name: str
    type: ParamType
    doc: str
    unit: str | None = None
    min: float | None = None
    max: float | None = None
    default: Any = None
    required: bool = False
    choices: list[str] | None = None
    max_length: int | None = None  # for strings

    def type_label(self) -> str:
        """The Python-style annotation shown to the model, e.g. ``float`` or ``Literal['red', 'green']``."""
        if self.type == "choice":
            return "Literal[" + ", ".join(repr(c) for c in self.choices or []) + "]"
        return _PY_TYPE_NAMES[self.type]

    def expected(self) -> str:
        """A short human description of what values are accepted (used in error messages)."""
        if self.type in ("float", "int"):
            lo = "-inf" if self.min is None else f"{self.min:g}"
            hi = "inf" if self.max is None else f"{self.max:g}"
            unit = f" {self.unit}" if self.unit else ""
            return f"{self.type} in [{lo}, {hi}]{unit}"
        if self.type == "choice":
            return "one of " + ", ".join(repr(c) for c in self.choices or [])
        if self.type == "str":
            return f"str of at most {self.max_length or 200} characters"
        if self.type == "person":
            return "a Person returned by get_people(), nearest_person() or wait_for_person()"
        return self.type


class Skill(BaseModel):
    """A built-in skill: a function the behaviour program may call."""

    name: str
    doc: str
    params: list[Param] = Field(default_factory=list)
    returns: str = "None"  # "None", "Person | None", "list[Person]", "str", "float"
    blocking: bool = True  # False: starts an activity that plays on in simulated time
    group: str = "misc"

    def param(self, name: str) -> Param | None:
        return next((p for p in self.params if p.name == name), None)

    def signature(self) -> str:
        parts = []
        for p in self.params:
            if p.required:
                parts.append(f"{p.name}: {p.type_label()}")
            else:
                parts.append(f"{p.name}: {p.type_label()} = {p.default!r}")
        return f"{self.name}({', '.join(parts)}) -> {self.returns}"

    def listing(self) -> str:
        """Python stub with docstring: how the code agent sees this skill."""
        lines = [f"def {self.signature()}:", f'    """{self.doc}']
        if self.params:
            lines.append("")
            lines.append("    Args:")
            for p in self.params:
                rng = ""
                if p.type in ("float", "int") and (p.min is not None or p.max is not None):
                    rng = f" Range [{p.min:g}, {p.max:g}]."
                unit = f" ({p.unit})" if p.unit else ""
                lines.append(f"        {p.name}{unit}: {p.doc}{rng}")
        lines.append(f"    {'Blocks until done.' if self.blocking else 'Returns at once; plays on in the background.'}")
        lines.append('    """')
        return "\n".join(lines)


class Joint(BaseModel):
    """A position-controlled degree of freedom, recorded as a trajectory channel."""

    name: str
    unit: str
    min: float
    max: float
    max_velocity: float  # unit per second
    rest: float = 0.0
    doc: str = ""


class BodySignals(BaseModel):
    """What the behaviour checks read on this body, so that they need no per-robot constants: which channel
    nods, which channels turn the gaze and the front, and how posture is read (genem.bench.checks.Body)."""

    nod: str  # the channel whose down-then-up is a nod (+ is down)
    gaze: list[str]  # joint channels added to the base heading: where the robot looks
    facing: list[str] = Field(default_factory=list)  # joint channels added to the base heading: where its front faces
    posture: Literal["head", "body"] = "head"  # head: lowered/asleep/upright from the nod channel; body: from height
    height: str | None = None  # the body-height channel (posture "body")
    legs: list[str] = Field(default_factory=list)  # foot-lift channels whose up-down is a leg wave


class RobotDescription(BaseModel):
    """One embodiment: its skills, its limits and how it is described in prompts."""

    name: str
    title: str
    summary: str
    joints: list[Joint]
    max_linear_speed: float  # m/s
    max_angular_speed: float  # rad/s
    radius: float  # m, footprint used for the safety distance
    skills: list[Skill]
    person_fields: dict[str, str]  # attribute -> doc, of the Person values perception returns
    # skill group -> the everyday words for it ("speech": "speak talk words voice"), so that feedback such as
    # "do not speak" finds the group it names (see genem.pipeline.edits)
    group_words: dict[str, str] = Field(default_factory=dict)
    # named start poses: pose -> joint -> position ("asleep": {"head_tilt": 0.7}); a scenario may start the robot
    # in one of them (Scenario.robot_pose), joints a pose leaves out start at their rest
    poses: dict[str, dict[str, float]] = Field(default_factory=dict)
    signals: BodySignals | None = None

    @model_validator(mode="after")
    def _poses_within_limits(self) -> "RobotDescription":
        joints = {j.name: j for j in self.joints}
        for pose, values in self.poses.items():
            for name, value in values.items():
                if name not in joints:
                    raise ValueError(f"pose {pose!r} sets {name!r}, which is not a joint of {self.name!r}")
                j = joints[name]
                if not j.min <= value <= j.max:
                    raise ValueError(f"pose {pose!r} puts {name} at {value}, outside [{j.min}, {j.max}]")
        if self.signals is not None:
            s = self.signals
            for name in [s.nod, *s.gaze, *s.facing, *s.legs, *([s.height] if s.height else [])]:
                if name not in joints:
                    raise ValueError(f"signals name {name!r}, which is not a joint of {self.name!r}")
        return self

    def start_positions(self, pose: str | None = None) -> dict[str, float]:
        """Where every joint starts: at its rest, or as the named start pose says (``None``: at rest)."""
        positions = {j.name: j.rest for j in self.joints}
        if pose is not None:
            try:
                positions.update(self.poses[pose])
            except KeyError:
                raise KeyError(f"robot {self.name!r} has no start pose {pose!r}; it has: "
                               f"{', '.join(self.poses) or 'none'}") from None
        return positions

    def skill(self, name: str) -> Skill | None:
        return next((s for s in self.skills if s.name == name), None)

    def joint(self, name: str) -> Joint:
        for j in self.joints:
            if j.name == name:
                return j
        raise KeyError(name)

    @property
    def skill_names(self) -> list[str]:
        return [s.name for s in self.skills]

    def api_listing(self) -> str:
        """The robot API as the code agent sees it: a Person type and every skill as a typed stub."""
        person = ["class Person:", '    """A snapshot of a person the robot perceives (read-only)."""']
        person += [f"    {name}: {doc}" for name, doc in self.person_fields.items()]
        body = [f"# Robot: {self.title}", f"# {self.summary}", "", "\n".join(person), ""]
        group = None
        for s in self.skills:
            if s.group != group:
                group = s.group
                body.append(f"# --- {group} ---")
            body.append(s.listing())
            body.append("")
        helpers = "# Pure helpers you may also call: math.sin/cos/tan/atan2/sqrt/pi/radians/degrees, min, max, abs, round, range, len"
        body.append(helpers)
        return "\n".join(body).rstrip() + "\n"

    def capability_text(self) -> str:
        """Plain-language capability list for the procedure agent (no code syntax)."""
        lines = [f"{self.title}. {self.summary}", "It can:"]
        for s in self.skills:
            first = s.doc.split(". ")[0].rstrip(".")
            lines.append(f"- {s.name}: {first}.")
        return "\n".join(lines) + "\n"
