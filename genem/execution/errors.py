"""Structured errors of behaviour programs. Their text is written for a person and for the LLM's repair loop."""

from __future__ import annotations

from pydantic import BaseModel


class ProgramError(BaseModel):
    """One reason a program was rejected before running (or stopped while running)."""

    code: str  # stable identifier, e.g. "forbidden-import", "argument-range"
    message: str
    line: int | None = None
    call: str | None = None
    argument: str | None = None
    expected: str | None = None
    given: str | None = None

    def __str__(self) -> str:
        where = f"line {self.line}: " if self.line is not None else ""
        return f"{where}{self.message}"


class ProgramRejected(Exception):
    """The validator refused a program; ``errors`` says why, each with line, call and argument."""

    def __init__(self, errors: list[ProgramError]):
        self.errors = errors
        super().__init__("; ".join(str(e) for e in errors))


class ParameterRejected(ProgramRejected):
    """The program is fine but a parameter override does not fit the behaviour function's parameters."""


class RunStopped(Exception):
    """Raised inside a run to end it with a structured error (budgets, bad arguments at run time)."""

    def __init__(self, error: ProgramError):
        self.error = error
        super().__init__(str(error))
