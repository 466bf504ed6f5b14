"""The null backend: a model that never answers usefully (an empty answer to every request).

It is the benchmark's baseline: whatever a behaviour scores with it comes from the pipeline's structure alone
(retrieval, fallbacks, grammars, repairs), so a figure printed beside it shows what the model adds.
"""

from __future__ import annotations

from genem.llm.base import LLMRequest, LLMResponse


class NullBackend:
    name = "null"
    model = "null"

    def __init__(self) -> None:
        self.calls = 0

    def complete(self, request: LLMRequest) -> LLMResponse:
        self.calls += 1
        return LLMResponse(text="", backend=self.name, model=self.model, finish_reason="stop")
