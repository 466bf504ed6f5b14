"""Recorded transcripts: a recorder around any backend, and a backend that plays a transcript back.

A transcript is JSON: ``{"backend", "model", "calls": [{"agent", "key", "request", "response"}]}``
where ``key`` is a hash of the request (messages, grammar, sampling). Playback answers a request with
the recorded response of the same key; if prompts have changed since recording, it falls back to the
next unused call of the same agent, in order, and counts that as a ``loose`` match.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path

from genem.llm.base import LLM, LLMError, LLMRequest, LLMResponse


def request_key(request: LLMRequest) -> str:
    data = request.model_dump(include={"agent", "messages", "grammar", "temperature", "seed", "max_tokens"})
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode("utf-8")).hexdigest()[:16]


class RecordingBackend:
    """Wraps a backend and writes every call to a transcript file (rewritten atomically after each call)."""

    def __init__(self, inner: LLM, path: str | Path):
        self.inner = inner
        self.name = inner.name
        self.model = inner.model
        self.path = Path(path)
        self.calls: list[dict] = []

    def complete(self, request: LLMRequest) -> LLMResponse:
        response = self.inner.complete(request)
        self.calls.append({"agent": request.agent, "key": request_key(request),
                           "request": request.model_dump(exclude={"grammar"}), "response": response.model_dump()})
        self._save()
        return response

    def _save(self) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        data = {"backend": self.inner.name, "model": self.inner.model, "calls": self.calls}
        fd, tmp = tempfile.mkstemp(dir=self.path.parent, prefix=f".{self.path.name}.")
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            json.dump(data, f, indent=1, ensure_ascii=False)
        os.replace(tmp, self.path)


class ReplayBackend:
    name = "replay"

    def __init__(self, path: str | Path):
        self.path = Path(path)
        try:
            data = json.loads(self.path.read_text(encoding="utf-8"))
            self.calls: list[dict] = list(data["calls"])
        except FileNotFoundError:
            raise LLMError(f"transcript not found: {self.path}") from None
        except (json.JSONDecodeError, KeyError, TypeError) as e:
            raise LLMError(f"transcript {self.path} is not a GenEM transcript: {e}") from None
        self.model = f"replay:{data.get('model', '?')}"
        self.used: set[int] = set()
        self.loose = 0

    def complete(self, request: LLMRequest) -> LLMResponse:
        key = request_key(request)
        index = next((i for i, c in enumerate(self.calls) if i not in self.used and c["key"] == key), None)
        if index is None:
            index = next((i for i, c in enumerate(self.calls)
                          if i not in self.used and c["agent"] == request.agent), None)
            if index is None:
                raise LLMError(f"transcript {self.path} has no more answers for the {request.agent} agent")
            self.loose += 1
        self.used.add(index)
        recorded = LLMResponse(**self.calls[index]["response"])
        return recorded.model_copy(update={"backend": self.name})
