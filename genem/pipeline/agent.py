"""What every agent shares: one call to the backend, with a retry when the answer cannot be parsed."""

from __future__ import annotations

from typing import Callable, TypeVar

from pydantic import BaseModel, Field

from genem.llm.base import LLM, LLMError, LLMRequest, Message, check_stage
from genem.pipeline.parsing import AnswerError

T = TypeVar("T")


class Attempt(BaseModel):
    raw: str
    error: str | None = None
    seconds: float = 0.0
    prompt_tokens: int = 0
    completion_tokens: int = 0


class StageRecord(BaseModel):
    """One agent's work in one round: its prompt, every raw answer, what was parsed."""

    agent: str
    messages: list[Message]
    attempts: list[Attempt] = Field(default_factory=list)
    parsed: dict | None = None
    error: str | None = None

    @property
    def seconds(self) -> float:
        return sum(a.seconds for a in self.attempts)

    @property
    def completion_tokens(self) -> int:
        return sum(a.completion_tokens for a in self.attempts)


class StageFailed(RuntimeError):
    """An agent gave no usable answer after its retries; ``record`` holds what it said."""

    def __init__(self, record: StageRecord):
        super().__init__(f"the {record.agent} agent gave no usable answer: {record.error}")
        self.record = record


def ask(llm: LLM, agent: str, messages: list[Message], parse: Callable[[str], T], *, grammar: str | None = None,
        max_tokens: int = 400, retries: int = 1, seed: int = 0, temperature: float = 0.0) -> tuple[T, StageRecord]:
    """Ask ``llm``; parse the answer; on an unusable answer retry (told what was wrong) up to ``retries`` times."""
    record = StageRecord(agent=agent, messages=messages)
    convo = list(messages)
    for attempt in range(retries + 1):
        request = LLMRequest(agent=agent, messages=convo, grammar=grammar, max_tokens=max_tokens, seed=seed + attempt,
                             temperature=temperature if attempt == 0 else max(temperature, 0.3))
        try:
            check_stage()  # the stage's deadline, whatever the backend (GENEM_STAGE_DEADLINE)
            response = llm.complete(request)
        except LLMError as e:
            record.error = str(e)
            raise StageFailed(record) from e
        entry = Attempt(raw=response.text, seconds=response.seconds, prompt_tokens=response.prompt_tokens,
                        completion_tokens=response.completion_tokens)
        record.attempts.append(entry)
        try:
            value = parse(response.text)
        except AnswerError as e:
            entry.error = str(e)
            convo = [*messages, Message(role="assistant", content=response.text),
                     Message(role="user", content=f"That answer cannot be used: {e}. Answer again in the form asked.")]
            continue
        record.parsed = value.model_dump() if isinstance(value, BaseModel) else {"value": value}
        return value, record
    record.error = record.attempts[-1].error
    raise StageFailed(record)
