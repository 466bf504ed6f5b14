"""Backend for any OpenAI-compatible chat-completions server, via the official ``openai`` client.

Tested against llama-cpp-python's server (``python -m llama_cpp.server``); written against the
subset of ``POST {base}/chat/completions`` and ``GET {base}/models`` that OpenAI, vLLM, Ollama
(``http://localhost:11434/v1``), llama.cpp's ``llama-server`` and LM Studio
(``http://localhost:1234/v1``) share: ``model``, ``messages``, ``max_tokens``, ``temperature``,
``seed``, ``stop``, ``response_format`` and the ``usage`` block of the answer.

Configuration: constructor arguments, else the environment: ``OPENAI_BASE_URL`` (default
``https://api.openai.com/v1``), ``OPENAI_API_KEY`` (required only for api.openai.com; local
servers get the placeholder ``"not-needed"``), ``GENEM_MODEL``. Without a model, the first id
that ``GET /models`` lists is used (meant for local servers that serve one model); for
api.openai.com that would be arbitrary, so the model must be named there.

Structured output (``request.json_schema``) goes down a ladder, and each instance remembers the
first rung that the server accepted (:attr:`OpenAIBackend.structured_mode`), so later requests
skip the failed probes; every downgrade is logged and kept in
:attr:`OpenAIBackend.format_fallbacks`:

1. ``"json_schema"``: ``{"type": "json_schema", "json_schema": {"name", "schema", "strict"}}``
   (OpenAI, vLLM, Ollama >= 0.5, LM Studio, llama.cpp's ``llama-server``).
2. ``"json_object_schema"``: ``{"type": "json_object", "schema": ...}``: llama-cpp-python's
   server, which turns the schema into a grammar (it answers rung 1 with a *500*
   validation error, not a 400).
3. ``"json_object"``: plain JSON mode (OpenAI requires the word "json" in the messages for it;
   from this rung down the schema is appended to the last user message, which satisfies that).
4. ``"text"``: no ``response_format``; the schema stays in the prompt only, and nothing
   guarantees the answer parses.

Where servers differ (and what this backend does about it):

- Unknown model names: OpenAI, vLLM, Ollama and LM Studio answer 404 (reported as "model 'x'
  not found on server ..."); llama-cpp-python's server silently uses its default model and
  echoes the requested name. ``verify_model=True`` checks the name against ``/models`` first.
- ``seed`` is honoured by llama.cpp, vLLM, Ollama and LM Studio; OpenAI treats it as best effort.
- Newer OpenAI models reject ``max_tokens`` in favour of ``max_completion_tokens``: on that 400
  the backend switches parameter names once and remembers it. Such reasoning models may also
  reject ``temperature``/``stop``; that error is reported, not worked around.
- OpenAI accepts at most 4 ``stop`` strings.
- ``request.grammar`` (GBNF) is sent as the non-standard ``grammar`` body field only with
  ``send_grammar=True`` (llama.cpp's servers understand it; others reject or ignore it), and
  never together with a ``response_format``.
- ``usage.prompt_tokens_details.cached_tokens`` (OpenAI, vLLM) fills ``cached_prompt_tokens``
  where present; servers that omit ``usage`` give 0 token counts.

Retries: connection errors, timeouts, 408, 429 and 5xx are retried up to ``max_retries`` times
with exponential backoff (``backoff`` * 2**attempt, capped at ``max_backoff``, honouring a
numeric ``Retry-After``). The ``openai`` client's own retries are switched off so that the
policy lives in one place.
"""

from __future__ import annotations

import json
import logging
import os
import random
import re
import time
from typing import Any, Callable, TypeVar
from urllib.parse import urlparse

from genem.llm.base import LLMError, LLMRequest, LLMResponse, Timer

try:  # the backend is optional: genem works offline without the openai client
    import openai
except ImportError:  # pragma: no cover - exercised only without the extra
    openai = None  # type: ignore[assignment]

log = logging.getLogger(__name__)

T = TypeVar("T")

DEFAULT_BASE_URL = "https://api.openai.com/v1"
PLACEHOLDER_KEY = "not-needed"
STRUCTURED_MODES = ("json_schema", "json_object_schema", "json_object", "text")
_FORMAT_WORDS = ("response_format", "json_schema", "json_object", "schema", "format")


class _FormatRejected(Exception):
    """The server refused the response_format of this rung (internal control flow)."""

    def __init__(self, mode: str, status: int, message: str) -> None:
        super().__init__(f"{mode} rejected ({status}): {message}")
        self.mode, self.status, self.message = mode, status, message


class OpenAIBackend:
    """An :class:`~genem.llm.base.LLM` talking to an OpenAI-compatible server (see module doc)."""

    name = "openai"

    def __init__(
        self,
        model: str | None = None,
        base_url: str | None = None,
        api_key: str | None = None,
        *,
        timeout: float = 120.0,
        max_retries: int = 3,
        backoff: float = 0.5,
        max_backoff: float = 8.0,
        strict_schema: bool = True,
        send_grammar: bool = False,
        verify_model: bool = False,
        client: Any | None = None,  # an ``openai.OpenAI`` to use instead (tests, proxies)
    ) -> None:
        if openai is None:
            raise LLMError(
                "the 'openai' package is not installed; install it (pip install openai) "
                "to use the OpenAI-compatible backend"
            )
        self.base_url = (base_url or os.environ.get("OPENAI_BASE_URL") or DEFAULT_BASE_URL).rstrip("/")
        key = api_key or os.environ.get("OPENAI_API_KEY")
        if not key:
            if self._is_openai_cloud:
                raise LLMError(f"OPENAI_API_KEY is not set (needed for {self.base_url})")
            key = PLACEHOLDER_KEY
        self.timeout = float(timeout)
        self.max_retries = max(0, int(max_retries))
        self.backoff = float(backoff)
        self.max_backoff = float(max_backoff)
        self.strict_schema = strict_schema
        self.send_grammar = send_grammar
        self.verify_model = verify_model
        legacy = os.environ.get("GENEM_MODEL", "")
        self._model: str | None = (model or os.environ.get("GENEM_REMOTE_MODEL")
                                   or (legacy if legacy and not legacy.lower().endswith(".gguf") else None))
        self._model_checked = False
        self._max_tokens_param = "max_tokens"
        #: first structured-output rung this server accepted; None until a schema request ran
        self.structured_mode: str | None = None
        #: rung used by the most recent request (None for requests without a schema)
        self.last_structured_mode: str | None = None
        #: (rung, reason) for every rung the server rejected
        self.format_fallbacks: list[tuple[str, str]] = []
        self._client = client or openai.OpenAI(
            base_url=self.base_url, api_key=key, timeout=self.timeout, max_retries=0
        )

    # ------------------------------------------------------------------ configuration
    @property
    def _is_openai_cloud(self) -> bool:
        return (urlparse(self.base_url).hostname or "").endswith("api.openai.com")

    @property
    def model(self) -> str:
        """The model name; asks the server's ``/models`` on first use when none was given."""
        if self._model is None:
            self._model = self._resolve_model()
        return self._model

    def list_models(self) -> list[str]:
        page = self._retrying(lambda: self._client.models.list(), "list models")
        return [m.id for m in getattr(page, "data", None) or []]

    def _resolve_model(self) -> str:
        if self._is_openai_cloud:
            raise LLMError(f"no model given for {self.base_url}: pass model= or set GENEM_REMOTE_MODEL")
        ids = self.list_models()
        if not ids:
            raise LLMError(
                f"no model given (pass model= or set GENEM_REMOTE_MODEL) and the server at "
                f"{self.base_url} lists no models"
            )
        self._model_checked = True
        return ids[0]

    def _check_model(self) -> None:
        if self._model_checked or not self.verify_model:
            return
        model = self.model
        if not self._model_checked:
            ids = self.list_models()
            if model not in ids:
                raise LLMError(
                    f"model {model!r} not found on server at {self.base_url} "
                    f"(available: {', '.join(ids) or 'none'})"
                )
            self._model_checked = True

    # ------------------------------------------------------------------ the call
    def complete(self, request: LLMRequest) -> LLMResponse:
        self._check_model()
        model = self.model
        if request.json_schema is None:
            self.last_structured_mode = None
            return self._complete_once(request, model, None)
        start = STRUCTURED_MODES.index(self.structured_mode) if self.structured_mode else 0
        last: _FormatRejected | None = None
        for mode in STRUCTURED_MODES[start:]:
            try:
                response = self._complete_once(request, model, mode)
            except _FormatRejected as rejected:
                last = rejected
                self.format_fallbacks.append((mode, f"{rejected.status}: {rejected.message}"))
                log.warning(
                    "server at %s rejected response_format %s (%s: %s); trying the next one",
                    self.base_url, mode, rejected.status, rejected.message,
                )
                continue
            self.structured_mode = mode
            self.last_structured_mode = mode
            return response
        # "text" sends no response_format, so it cannot be rejected as such; kept for safety
        raise LLMError(f"server at {self.base_url} rejected every response format: {last}")

    def _complete_once(self, request: LLMRequest, model: str, mode: str | None) -> LLMResponse:
        kwargs = self._kwargs(request, model, mode)

        def call():
            with Timer() as timer:
                result = self._client.chat.completions.create(**kwargs)
            return result, timer.seconds

        while True:
            try:
                completion, seconds = self._retrying(call, "chat completion", mode=mode, model=model)
                return self._response(completion, seconds, model)
            except _MaxTokensRejected as rejected:
                if "max_tokens" not in kwargs:  # already switched: do not loop
                    raise LLMError(
                        f"server returned 400 (chat completion at {self.base_url}): {rejected}"
                    ) from rejected
                self._max_tokens_param = "max_completion_tokens"
                kwargs["max_completion_tokens"] = kwargs.pop("max_tokens")

    def _kwargs(self, request: LLMRequest, model: str, mode: str | None) -> dict:
        messages = [{"role": m.role, "content": m.content} for m in request.messages]
        kwargs: dict[str, Any] = {
            "model": model,
            "messages": messages,
            self._max_tokens_param: request.max_tokens,
            "temperature": request.temperature,
            "seed": request.seed,
        }
        if request.stop:
            kwargs["stop"] = list(request.stop)
        schema = request.json_schema
        if mode is not None and schema is not None:
            if mode == "json_schema":
                kwargs["response_format"] = {
                    "type": "json_schema",
                    "json_schema": {
                        "name": _schema_name(schema, request.agent),
                        "schema": schema,
                        "strict": self.strict_schema,
                    },
                }
            else:
                _append_schema_hint(messages, schema)
                if mode == "json_object_schema":
                    kwargs["response_format"] = {"type": "json_object", "schema": schema}
                elif mode == "json_object":
                    kwargs["response_format"] = {"type": "json_object"}
        elif request.grammar and self.send_grammar:
            kwargs["extra_body"] = {"grammar": request.grammar}
        return kwargs

    def _response(self, completion: Any, seconds: float, model: str) -> LLMResponse:
        choices = getattr(completion, "choices", None) or []
        if not choices:
            raise LLMError(f"server at {self.base_url} returned a completion without choices")
        choice = choices[0]
        message = choice.message
        text = message.content or ""
        finish = choice.finish_reason
        if not text and getattr(message, "refusal", None):
            text, finish = message.refusal, "refusal"
        usage = getattr(completion, "usage", None)
        details = getattr(usage, "prompt_tokens_details", None) if usage is not None else None
        cached = getattr(details, "cached_tokens", None) if details is not None else None
        return LLMResponse(
            text=text,
            backend=self.name,
            model=getattr(completion, "model", None) or model,
            prompt_tokens=(getattr(usage, "prompt_tokens", None) or 0) if usage is not None else 0,
            completion_tokens=(getattr(usage, "completion_tokens", None) or 0) if usage is not None else 0,
            seconds=seconds,
            finish_reason=finish,
            cached_prompt_tokens=cached,
        )

    # ------------------------------------------------------------------ retries and errors
    def _retrying(
        self, fn: Callable[[], T], what: str, *, mode: str | None = None, model: str | None = None
    ) -> T:
        attempt = 0
        while True:
            try:
                return fn()
            except openai.APIConnectionError as exc:  # includes APITimeoutError
                error: Exception = exc
                retryable = True
            except openai.APIStatusError as exc:
                error = exc
                status = exc.status_code
                message = _error_message(exc)
                if status in (400, 422) and "max_completion_tokens" in message:
                    raise _MaxTokensRejected(message) from exc
                if mode not in (None, "text") and (
                    status in (400, 422)
                    or (status >= 500 and any(w in message.lower() for w in _FORMAT_WORDS))
                ):
                    raise _FormatRejected(mode, status, message) from exc
                retryable = status in (408, 429) or status >= 500
            if not retryable or attempt >= self.max_retries:
                raise self._translate(error, what, attempt, model) from error
            delay = self._delay(attempt, error)
            log.info("%s at %s failed (%s); retry %d in %.2f s", what, self.base_url,
                     type(error).__name__, attempt + 1, delay)
            time.sleep(delay)
            attempt += 1

    def _delay(self, attempt: int, error: Exception) -> float:
        delay = self.backoff * (2 ** attempt)
        response = getattr(error, "response", None)
        retry_after = None
        if response is not None:
            try:
                retry_after = float(response.headers.get("retry-after", ""))
            except (TypeError, ValueError):
                retry_after = None
        if retry_after is not None and retry_after >= 0:
            delay = retry_after
        delay = min(delay, self.max_backoff)
        return delay * (1 + 0.1 * random.random())

    def _translate(self, error: Exception, what: str, attempt: int, model: str | None) -> LLMError:
        url = self.base_url
        tries = f" after {attempt + 1} attempts" if attempt else ""
        if isinstance(error, openai.APITimeoutError):
            return LLMError(
                f"OpenAI-compatible server at {url} timed out after {self.timeout:g} s ({what}){tries}"
            )
        if isinstance(error, openai.APIConnectionError):
            return LLMError(f"cannot reach OpenAI-compatible server at {url}: {_connection_reason(error)}{tries}")
        assert isinstance(error, openai.APIStatusError)
        status, message = error.status_code, _error_message(error)
        if status in (401, 403):
            return LLMError(f"server at {url} rejected the API key ({status}): {message}")
        if status == 404:
            return self._not_found(model, message)
        if status == 429:
            return LLMError(f"server at {url} is rate limiting (429){tries}: {message}")
        return LLMError(f"server returned {status} ({what} at {url}){tries}: {message}")

    def _not_found(self, model: str | None, message: str) -> LLMError:
        url = self.base_url
        if model is None:
            return LLMError(f"no OpenAI-compatible API at {url} (404): {message}")
        try:
            ids = [m.id for m in self._client.models.list().data]
        except Exception:  # noqa: BLE001 - only used to word the error
            ids = None
        if ids is None:
            return LLMError(
                f"no OpenAI-compatible API at {url} (404 on /chat/completions and /models); "
                f"check the base URL (most servers need a '/v1' suffix): {message}"
            )
        if model not in ids:
            return LLMError(
                f"model {model!r} not found on server at {url} (available: {', '.join(ids) or 'none'})"
            )
        return LLMError(f"server returned 404 for model {model!r} at {url}: {message}")

    # ------------------------------------------------------------------ housekeeping
    def close(self) -> None:
        close = getattr(self._client, "close", None)
        if close is not None:
            close()

    def __enter__(self) -> "OpenAIBackend":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __repr__(self) -> str:
        return f"OpenAIBackend(base_url={self.base_url!r}, model={self._model!r})"


class _MaxTokensRejected(Exception):
    """The server wants ``max_completion_tokens`` instead of ``max_tokens`` (internal)."""


def _error_message(error: Any, limit: int = 400) -> str:
    body = getattr(error, "body", None)
    message = None
    if isinstance(body, dict):
        inner = body.get("error", body)
        if isinstance(inner, dict):
            message = inner.get("message") or inner.get("detail")
        elif isinstance(inner, str):
            message = inner
        if message is None and "detail" in body:
            message = body["detail"]
    elif isinstance(body, str) and body.strip():
        message = body
    if message is None:
        message = getattr(error, "message", None) or str(error)
    if not isinstance(message, str):
        message = json.dumps(message, default=str)
    message = " ".join(message.split())
    return message if len(message) <= limit else message[: limit - 3] + "..."


def _connection_reason(error: BaseException) -> str:
    seen: list[BaseException] = []
    current: BaseException | None = error
    while current is not None and current not in seen:
        seen.append(current)
        current = current.__cause__ or current.__context__
    for exc in seen:
        if isinstance(exc, ConnectionRefusedError):
            return "connection refused"
    for exc in seen:
        text = str(exc).lower()
        if "refused" in text:
            return "connection refused"
        if "name or service not known" in text or "nodename nor servname" in text or "getaddrinfo" in text:
            return f"unknown host ({exc})"
    deepest = seen[-1]
    return str(deepest) or type(deepest).__name__


def _schema_name(schema: dict, agent: str) -> str:
    raw = str(schema.get("title") or f"{agent}_output")
    name = re.sub(r"[^a-zA-Z0-9_-]", "_", raw)[:64]
    return name or "output"


def _append_schema_hint(messages: list[dict], schema: dict) -> None:
    """Put the schema into the prompt for rungs that cannot enforce it (appended to the last user
    message: some chat templates reject a system message that is not first)."""
    hint = "\n\nRespond with a single JSON object matching this JSON schema:\n" + json.dumps(schema)
    for message in reversed(messages):
        if message["role"] == "user":
            message["content"] = message["content"] + hint
            return
    messages.append({"role": "user", "content": hint.strip()})
