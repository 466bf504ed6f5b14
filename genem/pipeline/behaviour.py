"""The behaviour record: every round of a generation, enough to replay it, saved as behaviour.json."""

from __future__ import annotations

import json
from datetime import datetime, timezone
from pathlib import Path

from pydantic import BaseModel, Field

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
    example: str | None = None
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


class BehaviourRecord(BaseModel):
    version: int = RECORD_VERSION
    instruction: str
    robot: str
    scenario: str | None = None
    mode: str
    strategy: str
    backend: str
    model: str
    created: str = Field(default_factory=lambda: datetime.now(timezone.utc).isoformat(timespec="seconds"))
    rounds: list[Round] = Field(default_factory=list)

    @property
    def last(self) -> Round:
        return self.rounds[-1]


class Behaviour:
    """What :meth:`GenEM.generate` returns: the record, the code and the last simulated run."""

    def __init__(self, record: BehaviourRecord, result: RunResult | None):
        self.record = record
        self.result = result

    @property
    def ok(self) -> bool:
        return bool(self.record.rounds) and self.record.last.ok

    @property
    def code(self) -> str | None:
        return self.record.last.code if self.record.rounds else None

    @property
    def human(self) -> dict | None:
        return self.record.last.h

    @property
    def procedure(self) -> dict | None:
        return self.record.last.r

    @property
    def error(self) -> str | None:
        return self.record.last.error if self.record.rounds else None

    def to_json(self) -> str:
        return json.dumps(self.record.model_dump(mode="json"), indent=1, ensure_ascii=False)

    def save(self, out: str | Path, render: set[str] | None = None) -> dict[str, Path]:
        """Write behaviour.json and (if the behaviour ran) its trajectory, trace, program and clips to ``out``."""
        from genem.execution.artifacts import atomic_dir, write_run

        out = Path(out)
        if self.result is not None:
            return write_run(self.result, out, render, extra={"behaviour.json": self.to_json()})
        with atomic_dir(out) as tmp:
            (tmp / "behaviour.json").write_text(self.to_json(), encoding="utf-8")
            if self.code:
                (tmp / "program.py").write_text(self.code, encoding="utf-8")
        return {p.name: p for p in sorted(out.iterdir())}

    @classmethod
    def load_record(cls, path: str | Path) -> BehaviourRecord:
        return BehaviourRecord.model_validate_json(Path(path).read_text(encoding="utf-8"))
