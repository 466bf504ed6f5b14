"""LLM backends behind one protocol: local (llama.cpp, the default), openai (any compatible server), replay,
null (never answers usefully: the benchmarks' baseline)."""

from __future__ import annotations

from pathlib import Path

from genem.llm.base import LLM, LLMError, LLMRequest, LLMResponse, Message

BACKENDS = ("local", "openai", "replay", "null")


def make_backend(name: str = "local", *, model: str | None = None, base_url: str | None = None,
                 api_key: str | None = None, replay: str | Path | None = None,
                 record: str | Path | None = None) -> LLM:
    """Build a backend by name; ``record`` wraps it so every call is written to a transcript."""
    if name == "local":
        from genem.llm.local import LocalBackend

        backend: LLM = LocalBackend(model)
    elif name == "openai":
        from genem.llm.openai_backend import OpenAIBackend

        backend = OpenAIBackend(model=model, base_url=base_url, api_key=api_key)
    elif name == "replay":
        from genem.llm.replay import ReplayBackend

        if replay is None:
            raise LLMError("the replay backend needs a transcript: --replay FILE")
        backend = ReplayBackend(replay)
    elif name == "null":
        from genem.llm.null import NullBackend

        backend = NullBackend()
    else:
        raise LLMError(f"unknown backend {name!r}; choose one of: {', '.join(BACKENDS)}")
    if record is not None:
        from genem.llm.replay import RecordingBackend

        backend = RecordingBackend(backend, record)
    return backend


__all__ = ["BACKENDS", "LLM", "LLMError", "LLMRequest", "LLMResponse", "Message", "make_backend"]
