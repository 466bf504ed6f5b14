"""One protocol for every LLM backend: a chat request in, text and timings out."""

from __future__ import annotations

import time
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
