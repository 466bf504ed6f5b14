"""The behaviour record: every round of a generation, enough to replay it, saved as behaviour.json."""

from __future__ import annotations

import difflib
import json
import uuid
from datetime import datetime, timezone
from pathlib import Path

from pydantic import BaseModel, Field, ValidationError

from genem.execution.errors import ProgramError
from genem.execution.runner import RunResult
from genem.pipeline.agent import StageRecord
from genem.pipeline.critic import Critique

RECORD_VERSION = 1


class CodeAttempt(BaseModel):
    code: str | None
    stage: StageRecord
    errors: list[ProgramError] = Field(default_factory=list)  # validation or run errors fed back for repair


class Candidate(BaseModel):
    index: int
    example: str | None = None  # the worked example adapted (or, when assembled, the assembled function's name)
    assembled: bool = False  # built from the procedure's steps (genem.pipeline.assemble)
    composed: bool = False  # built from the instruction's clauses (genem.pipeline.compose)
    attempts: list[CodeAttempt] = Field(default_factory=list)
    code: str | None = None
    ok: bool = False
    critique: Critique | None = None


class Round(BaseModel):
    index: int
    kind: str = "generate"
    text: str  # the instruction (or, in later rounds, the feedback)
    stages: dict[str, StageRecord] = Field(default_factory=dict)
    h: dict | None = None
    r: dict | None = None
    retrieved: dict[str, list[str]] = Field(default_factory=dict)
    candidates: list[Candidate] = Field(default_factory=list)
    chosen: int | None = None
    code: str | None = None
    ok: bool = False
    error: str | None = None
    error_kind: str | None = None  # "input", "llm", "code"
    seconds: float = 0.0
    run: dict | None = None  # trace summary of the final run
    plan: dict | None = None  # feedback rounds: f_cot, f_hat, redo
    diff: str | None = None  # feedback and tune rounds: the code change
    preference: str | None = None  # a preference note this feedback created or strengthened
    edits: list[str] = Field(default_factory=list)  # feedback rounds: the structural edits applied, if any
    refused: list[str] = Field(default_factory=list)  # skills feedback ruled out: this and later rounds never call them
    grounding: dict | None = None  # what the instruction states outright (genem.pipeline.grounding)
    # what the critic looked for in the run and did not find (genem.pipeline.critic.Critique.shortfalls): a
    # program that ran but left something out is not "ok"
    missing: list[str] = Field(default_factory=list)


class BehaviourRecord(BaseModel):
    version: int = RECORD_VERSION
    id: str = Field(default_factory=lambda: uuid.uuid4().hex)  # which behaviour a folder holds
    instruction: str
    robot: str
    scenario: str | None = None
    mode: str
    strategy: str
    backend: str
    model: str
    base_url: str | None = None  # the server, for an OpenAI-compatible backend: later rounds use the same one
    seed: int = 0
    render: list[str] = Field(default_factory=list)  # the clip formats the folder has: later rounds render them
    created: str = Field(default_factory=lambda: datetime.now(timezone.utc).isoformat(timespec="seconds"))
    rounds: list[Round] = Field(default_factory=list)
    undone: list[Round] = Field(default_factory=list)  # rounds taken back with --undo, newest last

    @property
    def last(self) -> Round:
        return self.rounds[-1]


MAX_RECORD_BYTES = 64 << 20


def record_problem(record: BehaviourRecord) -> str | None:
    """What makes a well-typed record unusable, in words (None if nothing): the checks types cannot make."""
    from genem.execution.artifacts import parse_formats
    from genem.pipeline.codegen import STRATEGIES
    from genem.pipeline.session import MODES
    from genem.robots import ROBOTS
    from genem.sim.scenarios import ScenarioError, check_scenario

    if not 1 <= record.version <= RECORD_VERSION:
        return f"version {record.version}; this genem reads records of version {RECORD_VERSION}"
    if not record.rounds:
        return "rounds: it has none"
    # (the backend may be any object an API user gave GenEM: the command line checks it where it needs one)
    for name, value, known in (("robot", record.robot, ROBOTS), ("mode", record.mode, MODES),
                               ("strategy", record.strategy, STRATEGIES)):
        if value not in known:
            return f"{name}: {value[:60]!r} is not one of {', '.join(known)}"
    if record.scenario is not None:
        try:
            check_scenario(record.scenario)
        except KeyError as e:
            return f"scenario: {e.args[0] if e.args else record.scenario}"
        except (ScenarioError, OSError, ValueError) as e:
            return f"scenario: {e}"
    try:
        parse_formats(",".join(record.render))
    except ValueError as e:
        return f"render: {e}"
    for where, rounds in (("rounds", record.rounds), ("undone", record.undone)):
        for i, rnd in enumerate(rounds):
            if rnd.chosen is not None and not 0 <= rnd.chosen < len(rnd.candidates):
                return f"{where}.{i}.chosen: {rnd.chosen} is not one of its {len(rnd.candidates)} candidates"
    return None


def current_round(record: BehaviourRecord) -> Round | None:
    """The round whose program is the behaviour now: the last one that produced a working program."""
    return next((r for r in reversed(record.rounds) if r.ok and r.code), None)


def code_diff(old: str, new: str, old_index: int, new_index: int) -> str:
    return "".join(difflib.unified_diff(old.splitlines(keepends=True), new.splitlines(keepends=True),
                                        fromfile=f"round {old_index}", tofile=f"round {new_index}"))


def run_summary(result: RunResult) -> dict:
    return {"ok": result.ok, "duration_s": result.trajectory.duration, "calls": len(result.trace),
            "interventions": len(result.interventions)}


class Behaviour:
    """What :meth:`GenEM.generate` returns: the record of every round (``record``, saved as behaviour.json), the
    current program (``code``) and its last simulated run (``result``: trajectory and trace).

    ``ran``: the program ran to the end; ``missing``: what the critic looked for in the run and did not find;
    ``ok``: both (it ran and nothing is missing). ``feedback``, ``tune``, ``edit`` and ``undo`` add or take back
    rounds; ``save`` writes the folder (keeping files genem did not write) and ``Behaviour.load`` reads one."""

    def __init__(self, record: BehaviourRecord, result: RunResult | None, failed: Round | None = None):
        self.record = record
        self.result = result
        self.failed = failed  # a feedback request refused before it became a round
        self.session = None  # set by the session that returns it
        self.library = None  # the learned-skill library its program may call (set by load, or by the session)

    @property
    def ran(self) -> bool:
        """The current program ran to the end (it may still leave out something asked: see ``missing``)."""
        return self.failed is None and bool(self.record.rounds) and self.record.last.ok

    @property
    def missing(self) -> list[str]:
        """What the critic looked for in the run and did not find (the procedure's skills, the instruction's
        stated values and prohibitions, the social norms, any expressive action)."""
        return list(self.record.last.missing) if self.ran else []

    @property
    def ok(self) -> bool:
        """Earned: the program ran **and** the critic found in its trace what was asked."""
        return self.ran and not self.missing

    @property
    def code(self) -> str | None:
        return self.record.last.code if self.record.rounds else None

    def feedback(self, text: str, seed: int = 0) -> "Behaviour":
        """A feedback round (needs the session that made or loaded this behaviour: see GenEM.feedback)."""
        if self.session is None:
            raise BehaviourError("this behaviour has no session; use GenEM(...).feedback(behaviour, text)")
        return self.session.feedback(self, text, seed)

    @property
    def human(self) -> dict | None:
        return self.record.last.h

    @property
    def procedure(self) -> dict | None:
        return self.record.last.r

    @property
    def error(self) -> str | None:
        if self.failed is not None:
            return self.failed.error
        return self.record.last.error if self.record.rounds else None

    def to_json(self) -> str:
        return json.dumps(self.record.model_dump(mode="json"), indent=1, ensure_ascii=False)

    def save(self, out: str | Path, render: set[str] | None = None, replace: bool | None = None) -> dict[str, Path]:
        """Write behaviour.json and (if the behaviour ran) its trajectory, trace, program and clips to ``out``.
        A folder that already has files is written into only with ``replace`` (None: only if the folder holds
        this same behaviour, saved before), and then only the files genem wrote there are replaced
        (genem.execution.artifacts.user_folder). The formats rendered are recorded, so later rounds render them
        again."""
        from genem.execution.artifacts import user_folder, write_run

        out = Path(out)
        if replace is None:
            replace = self._lives_in(out)
        if render is not None:
            self.record.render = sorted(render)
        if self.result is not None:
            return write_run(self.result, out, set(self.record.render),
                             extra={"behaviour.json": self.to_json()}, replace=replace)
        with user_folder(out, replace) as tmp:
            (tmp / "behaviour.json").write_text(self.to_json(), encoding="utf-8")
            if self.code:
                (tmp / "program.py").write_text(self.code, encoding="utf-8")
        from genem.execution.artifacts import manifest

        return {name: out / name for name in sorted(manifest(out))}

    def _lives_in(self, out: Path) -> bool:
        try:
            saved = self.load_record(out / "behaviour.json")
        except (OSError, ValueError):
            return False
        return saved.id == self.record.id

    @classmethod
    def load_record(cls, path: str | Path) -> BehaviourRecord:
        """The record in ``path``; BehaviourError, one line naming the file and what is wrong, if it is not one
        genem can use (not JSON, wrong types, missing fields, an unknown robot or scenario, a newer version)."""
        path = Path(path)
        try:
            size = path.stat().st_size
            if size > MAX_RECORD_BYTES:  # checked before reading: a huge file is never read whole
                raise BehaviourError(f"{path} is {size} bytes; a behaviour record is at most {MAX_RECORD_BYTES} bytes")
            text = path.read_bytes().decode("utf-8")
        except UnicodeDecodeError as e:
            raise BehaviourError(f"{path} is not a readable behaviour record: not UTF-8 text (byte {e.start})") from None
        except OSError as e:
            raise BehaviourError(f"cannot read {path}: {e.strerror or e}") from None
        try:
            record = BehaviourRecord.model_validate_json(text)
        except ValidationError as e:
            problems = e.errors()
            first = problems[0]
            where = ".".join(str(x) for x in first["loc"])
            more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
            raise BehaviourError(f"{path} is not a readable behaviour record: {where + ': ' if where else ''}"
                                 f"{' '.join(str(first['msg']).split())}{more}") from None
        problem = record_problem(record)
        if problem:
            raise BehaviourError(f"{path} is not a readable behaviour record: {problem}")
        return record

    # --- rounds without the model -------------------------------------------------------------------------

    @classmethod
    def load(cls, folder: str | Path, library=None) -> "Behaviour":
        """A saved behaviour, its current program run again in the simulator (runs are deterministic), with the
        motifs and the ``library``'s learned skills it may call."""
        path = Path(folder) / "behaviour.json"
        if not path.is_file():
            raise BehaviourError(f"no behaviour.json in {folder}")
        record = cls.load_record(path)
        behaviour = cls(record, None)
        behaviour.library = library
        try:
            behaviour.result = behaviour._run_current()
        except BehaviourError as e:
            raise BehaviourError(f"{path}: {e}") from None
        return behaviour

    def callable(self, code: str | None = None) -> list:
        """The motifs and learned skills the program may call (but those ``code`` defines itself: its own
        function of the same name wins, as when it runs)."""
        from genem.execution.runner import defined_functions
        from genem.skills.library import callable_code

        own = defined_functions(code) if code else set()
        return [c for c in callable_code(self.record.robot, self.library) if c.name not in own]

    def _current(self) -> Round:
        current = current_round(self.record)
        if current is None:
            raise BehaviourError("the behaviour has no working program")
        return current

    def _run_current(self) -> RunResult | None:
        if current_round(self.record) is None:
            return None
        from genem.execution import run_program

        from genem.execution.errors import ProgramRejected

        try:
            return run_program(self._current().code, self.record.robot, self.record.scenario or "empty",
                               learned=self.callable())
        except ProgramRejected as e:
            hint = " (a learned skill it calls may be missing: --library?)" if any(
                x.code == "undefined-name" for x in e.errors) else ""
            raise BehaviourError(f"the program of round {self._current().index} does not pass the checks{hint}: "
                                 f"{'; '.join(str(x) for x in e.errors)}") from None

    def undo(self) -> Round:
        """Take back the last feedback or tune round (kept in ``record.undone``)."""
        if len(self.record.rounds) < 2:
            raise BehaviourError("nothing to undo: the behaviour has only its first round")
        taken = self.record.rounds.pop()
        self.record.undone.append(taken)
        self.result = self._run_current()
        return taken

    def tune(self, params: dict) -> Round:
        """Change the behaviour function's parameters without any LLM call. The round is kept only if the
        program still runs to the end; otherwise BehaviourError says why and the behaviour is unchanged."""
        from genem.execution import validate
        from genem.execution.runner import check_params, run_program
        from genem.pipeline.codegen import apply_parameters
        from genem.robots import load_robot

        current = self._current()
        learned = self.callable(current.code)
        program = validate(current.code, load_robot(self.record.robot),
                           learned={c.name: c.signature for c in learned})
        check_params(program, params)  # raises ParameterRejected naming what was wrong
        code = apply_parameters(current.code, program.entry, params)
        result = run_program(code, self.record.robot, self.record.scenario or "empty", learned=learned)
        if not result.ok:
            raise BehaviourError(f"with {', '.join(f'{k}={v!r}' for k, v in params.items())} the program stops: "
                                 f"{result.error}; nothing was changed")
        return self._append_round(current, "tune", ", ".join(f"{k}={v!r}" for k, v in params.items()), code, result)

    def edit(self, code: str, note: str = "program.py edited by hand") -> Round:
        """A program written or changed by a person becomes the behaviour's next round: validated (with the
        motifs and learned skills it may call), run, and diffed against the current one. Raises ProgramRejected
        (naming every problem) or BehaviourError if it does not run to the end; the behaviour is then unchanged."""
        from genem.execution.runner import run_program

        current = self._current()
        result = run_program(code, self.record.robot, self.record.scenario or "empty", learned=self.callable())
        if not result.ok:
            raise BehaviourError(f"the edited program stops: {result.error}; nothing was changed")
        return self._append_round(current, "edit", note, code, result)

    def _append_round(self, current: Round, kind: str, text: str, code: str, result: RunResult) -> Round:
        """A round made without the model (tune, edit) from a program that ran: it keeps the current round's
        reasoning, refusals and grounding, is judged by the critic and diffed, and becomes the current round."""
        rnd = Round(index=len(self.record.rounds), kind=kind, text=text, h=current.h, r=current.r, code=code,
                    ok=True, run=run_summary(result), refused=list(current.refused), grounding=current.grounding)
        self._keep_candidate(current, rnd, code)
        self._judge(rnd, result)
        rnd.diff = code_diff(current.code, code, current.index, rnd.index)
        self.record.rounds.append(rnd)
        self.result = result
        return rnd

    @staticmethod
    def _judge(rnd: Round, result: RunResult) -> None:
        """What the critic misses in a round made without the model (tune, edit): the procedure's skills and the
        instruction's stated values and prohibitions, looked for in the new run."""
        from genem.pipeline.critic import critique
        from genem.pipeline.grounding import Grounding

        g = Grounding(**rnd.grounding) if rnd.grounding else None
        rnd.missing = critique(result, (rnd.r or {}).get("skills", []), g).shortfalls(rnd.refused)

    @staticmethod
    def _keep_candidate(current: Round, rnd: Round, code: str) -> None:
        if current.chosen is not None and current.candidates:  # later feedback still knows what was adapted
            was = current.candidates[current.chosen]
            rnd.candidates = [Candidate(index=0, example=was.example, assembled=was.assembled,
                                        composed=was.composed, code=code, ok=True)]
            rnd.chosen = 0


class BehaviourError(ValueError):
    """A behaviour folder or record that cannot be used as asked (missing, corrupt, nothing to undo)."""
