"""One protocol for every LLM backend: a chat request in, text and timings out."""

from __future__ import annotations

import math
import os
import time
from contextvars import ContextVar
from typing import Literal, Protocol

from pydantic import BaseModel, Field

Role = Literal["system", "user", "assistant"]


class Message(BaseModel):
    role: Role
    content: str


class LLMRequest(BaseModel):
    """What an agent asks a backend. ``grammar`` (GBNF) constrains decoding where the backend supports it (the
    local model; OpenAI-compatible servers that take one)."""

    agent: str  # "instruction", "procedure", "codegen", "feedback", "end_to_end"
    messages: list[Message]
    max_tokens: int = 512
    temperature: float = 0.0
    seed: int = 0
    stop: list[str] = Field(default_factory=list)
    repeat_penalty: float = 1.15  # local backend: small models loop without it
    grammar: str | None = None


class LLMResponse(BaseModel):
    text: str
    backend: str
    model: str
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float = 0.0
    finish_reason: str | None = None
    cached_prompt_tokens: int | None = None  # where the backend can tell

    @property
    def tokens_per_second(self) -> float:
        return self.completion_tokens / self.seconds if self.seconds > 0 else 0.0


class LLMError(RuntimeError):
    """A backend could not answer: unreachable server, missing model, bad configuration."""


class LLM(Protocol):
    name: str  # backend name: "local", "openai", "replay"
    model: str

    def complete(self, request: LLMRequest) -> LLMResponse: ...


class Timer:
    """Wall-clock timing of one call."""

    def __enter__(self) -> "Timer":
        self.start = time.perf_counter()
        self.seconds = 0.0
        return self

    def __exit__(self, *exc) -> None:
        self.seconds = time.perf_counter() - self.start


# --- the stage deadline --------------------------------------------------------------------------------------

STAGE_DEADLINE_ENV = "GENEM_STAGE_DEADLINE"
DEFAULT_STAGE_DEADLINE_S = 1800.0
MAX_DEADLINE_S = 1e6

# (stage, its seconds, when it ends on time.monotonic()) of the stage this thread is in; None outside a stage
_stage: ContextVar[tuple[str, float, float] | None] = ContextVar("genem_stage", default=None)


def stage_deadline_s() -> float:
    """The seconds one stage (instruction, procedure, code, feedback) may take, all its requests, retries and
    repairs together: ``GENEM_STAGE_DEADLINE``, else DEFAULT_STAGE_DEADLINE_S."""
    text = os.environ.get(STAGE_DEADLINE_ENV)
    if not text:
        return DEFAULT_STAGE_DEADLINE_S
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and 0 < value < MAX_DEADLINE_S):
        raise LLMError(f"{STAGE_DEADLINE_ENV} must be a positive number of seconds, not {text!r}")
    return value


def begin_stage(name: str, seconds: float | None = None) -> None:
    """Start the clock of stage ``name`` (ending the one before) in this thread."""
    seconds = stage_deadline_s() if seconds is None else seconds
    _stage.set((name, seconds, time.monotonic() + seconds))


def end_stage() -> None:
    _stage.set(None)


def stage_time_left() -> tuple[str, float, float] | None:
    """(stage, its seconds, seconds left) of the current stage, or None outside one."""
    current = _stage.get()
    if current is None:
        return None
    name, seconds, ends = current
    return name, seconds, ends - time.monotonic()


def check_stage() -> None:
    """LLMError if the current stage has used up its time: called before every request, whatever the backend."""
    current = stage_time_left()
    if current is not None and current[2] <= 0:
        raise LLMError(f"the {current[0]} stage took longer than {current[1]:g} s ({STAGE_DEADLINE_ENV}); nothing "
                       "more was asked")
