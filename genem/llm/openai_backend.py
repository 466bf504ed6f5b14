"""Backend for any OpenAI-compatible chat-completions server, via the official ``openai`` client.

Tested against llama-cpp-python's server (``python -m llama_cpp.server``); written against the
subset of ``POST {base}/chat/completions`` and ``GET {base}/models`` that OpenAI, vLLM, Ollama
(``http://localhost:11434/v1``), llama.cpp's ``llama-server`` and LM Studio
(``http://localhost:1234/v1``) share: ``model``, ``messages``, ``max_tokens``, ``temperature``,
``seed``, ``stop`` and the ``usage`` block of the answer.

Configuration: constructor arguments, else the environment: ``OPENAI_BASE_URL`` (default
``https://api.openai.com/v1``), ``OPENAI_API_KEY`` (required only for api.openai.com; local
servers get the placeholder ``"not-needed"``), ``GENEM_REMOTE_MODEL``. Without a model, the first id
that ``GET /models`` lists is used (meant for local servers that serve one model); for
api.openai.com that would be arbitrary, so the model must be named there.

Grammars: a request's GBNF grammar (every agent sends one) is given to servers that constrain decoding with it,
as the local model is: llama.cpp's servers take it as the ``grammar`` body field, vLLM (xgrammar) as
``guided_grammar``. Which one a server takes is found once per backend (:attr:`OpenAIBackend.grammar_field`): the
first request tries ``grammar``, then ``guided_grammar`` if the server refuses the field, then none; a server that
takes neither (api.openai.com is not asked) gets plain requests, and validation and repair do the rest.

Where servers differ (and what this backend does about it):

- Unknown model names: OpenAI, vLLM, Ollama and LM Studio answer 404 (reported as "model 'x'
  not found on server ..."); llama-cpp-python's server silently uses its default model and
  echoes the requested name. ``verify_model=True`` checks the name against ``/models`` first.
- ``seed`` is honoured by llama.cpp, vLLM, Ollama and LM Studio; OpenAI treats it as best effort.
- Newer OpenAI models reject ``max_tokens`` in favour of ``max_completion_tokens``: on that 400
  the backend switches parameter names once and remembers it. Such reasoning models may also
  reject ``temperature``/``stop``; that error is reported, not worked around.
- OpenAI accepts at most 4 ``stop`` strings.
- ``usage.prompt_tokens_details.cached_tokens`` (OpenAI, vLLM) fills ``cached_prompt_tokens``
  where present; servers that omit ``usage`` give 0 token counts.

Retries are this backend's own, as the ``openai`` client would make them (connection errors, timeouts, 408, 409,
429 and 5xx, up to ``max_retries`` times with exponential backoff, honouring ``Retry-After``), but all within one
deadline per request (``deadline`` / ``GENEM_REQUEST_DEADLINE``, 300 s, however slowly the server sends) and within
what is left of the stage's deadline (``GENEM_STAGE_DEADLINE``, see genem.llm.base); an answer that is not JSON,
not UTF-8 or not a chat completion, and every other failure, comes back as one :class:`~genem.llm.base.LLMError`
line naming the server.
"""

from __future__ import annotations

import json
import logging
import os
import time
from typing import Any, Callable, TypeVar
from urllib.parse import urlparse

from genem.llm.base import STAGE_DEADLINE_ENV, LLMError, LLMRequest, LLMResponse, Timer, stage_time_left

try:  # the backend is optional: genem works offline without the openai client
    import openai
except ImportError:  # pragma: no cover - exercised only without the extra
    openai = None  # type: ignore[assignment]

log = logging.getLogger(__name__)

T = TypeVar("T")

DEFAULT_BASE_URL = "https://api.openai.com/v1"
PLACEHOLDER_KEY = "not-needed"
GRAMMAR_FIELDS = ("grammar", "guided_grammar")  # llama.cpp's servers; vLLM
MAX_ANSWER_CHARS = 20_000  # an answer longer than this is cut (every agent asks for at most 512 tokens)


class _Late(Exception):
    """A call ran past the time it was given (internal)."""


def _within(seconds: float, fn: Callable[[], T]) -> T:
    """``fn()``, or _Late once ``seconds`` have passed (the call is left to finish on its own daemon thread; its
    answer is dropped)."""
    import threading

    box: dict = {}

    def run() -> None:
        try:
            box["value"] = fn()
        except BaseException as e:  # noqa: BLE001 - re-raised in the caller's thread
            box["error"] = e

    worker = threading.Thread(target=run, daemon=True)
    worker.start()
    worker.join(max(0.0, seconds))
    if worker.is_alive():
        raise _Late()
    if "error" in box:
        raise box["error"]
    return box["value"]


MAX_RETRY_WAIT_S = 60.0  # a Retry-After longer than this is not waited for


class _FieldRejected(Exception):
    """The server refused a body field (internal control flow)."""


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
        deadline: float | None = None,
        max_retries: int = 3,
        send_grammar: bool | None = None,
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
        # the whole request, however the server sends it: the per-read timeout alone lets a server that sends one
        # byte every few seconds hold a generation forever
        self.deadline = float(deadline if deadline is not None else os.environ.get("GENEM_REQUEST_DEADLINE", 300.0))
        if not (self.deadline > 0):
            raise LLMError(f"the request deadline must be a positive number of seconds, not {self.deadline}")
        self.max_retries = max(0, int(max_retries))
        self.send_grammar = send_grammar  # None: find out (see the module docstring); False: never; True: "grammar"
        #: the body field this server takes a GBNF grammar in; "" if none; None until a grammar request ran
        self.grammar_field: str | None = None if send_grammar is None else ("grammar" if send_grammar else "")
        if send_grammar is None and self._is_openai_cloud:
            self.grammar_field = ""
        self.verify_model = verify_model
        legacy = os.environ.get("GENEM_MODEL", "")
        self._model: str | None = (model or os.environ.get("GENEM_REMOTE_MODEL")
                                   or (legacy if legacy and not legacy.lower().endswith(".gguf") else None))
        self._model_checked = False
        self._max_tokens_param = "max_tokens"
        # retries are this backend's own (_retrying), so that the deadline covers them and the error names why
        self._client = client or openai.OpenAI(base_url=self.base_url, api_key=key, timeout=self.timeout,
                                               max_retries=0)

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
        if not request.grammar or self.grammar_field == "":
            return self._complete_once(request, model, None)
        fields = [self.grammar_field] if self.grammar_field else list(GRAMMAR_FIELDS)
        for field in fields:
            try:
                response = self._complete_once(request, model, field)
            except _FieldRejected as rejected:
                log.info("server at %s does not take a grammar as %r (%s)", self.base_url, field, rejected)
                continue
            self.grammar_field = field
            return response
        self.grammar_field = ""  # neither: plain requests from now on; validation does the rest
        return self._complete_once(request, model, None)

    def _complete_once(self, request: LLMRequest, model: str, grammar_field: str | None) -> LLMResponse:
        kwargs = self._kwargs(request, model, grammar_field)

        def call():
            with Timer() as timer:
                result = self._client.chat.completions.create(**kwargs)
            return result, timer.seconds

        while True:
            try:
                completion, seconds = self._retrying(call, "chat completion", model=model,
                                                     field=grammar_field)
                try:
                    return self._response(completion, seconds, model)
                except LLMError:
                    raise
                except Exception as e:  # noqa: BLE001 - whatever shape a server's answer has, one line
                    raise self._not_a_completion(e) from e
            except _MaxTokensRejected as rejected:
                if "max_tokens" not in kwargs:  # already switched: do not loop
                    raise LLMError(
                        f"server returned 400 (chat completion at {self.base_url}): {rejected}"
                    ) from rejected
                self._max_tokens_param = "max_completion_tokens"
                kwargs["max_completion_tokens"] = kwargs.pop("max_tokens")

    def _kwargs(self, request: LLMRequest, model: str, grammar_field: str | None) -> dict:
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
        if grammar_field and request.grammar:
            kwargs["extra_body"] = {grammar_field: request.grammar}
        return kwargs

    def _response(self, completion: Any, seconds: float, model: str) -> LLMResponse:
        if isinstance(completion, (str, bytes, dict, list)) or not hasattr(completion, "choices"):
            raise self._not_a_completion(TypeError(f"{type(completion).__name__} {str(completion)[:80]!r}"))
        choices = getattr(completion, "choices", None) or []
        if not choices:
            raise LLMError(f"server at {self.base_url} returned a completion without choices")
        choice = choices[0]
        message = choice.message
        text = message.content or ""
        if not isinstance(text, str):
            raise LLMError(f"server at {self.base_url} returned an answer that is not text")
        if len(text) > MAX_ANSWER_CHARS:  # what an agent asked for is a few hundred tokens: the rest is not kept
            text, choice.finish_reason = text[:MAX_ANSWER_CHARS], "length"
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
    def _retrying(self, fn: Callable[[], T], what: str, *, model: str | None = None,
                  field: str | None = None) -> T:
        """``fn()`` (one request), retried after connection errors, timeouts, 408, 409, 429 and 5xx up to
        ``max_retries`` times with exponential backoff (honouring Retry-After), all of it within the request
        deadline and what is left of the stage's (genem.llm.base.stage_time_left); every error as one LLMError
        line."""
        allowed, stage = self.deadline, stage_time_left()
        if stage is not None and stage[2] < allowed:
            allowed = stage[2]
        ends = time.monotonic() + allowed
        attempt, last = 0, None
        while True:
            try:
                return _within(ends - time.monotonic(), fn)
            except _Late:
                raise self._late(what, allowed, stage, attempt, last) from None
            except openai.APIConnectionError as exc:  # includes APITimeoutError
                error: Exception = exc
            except openai.APIStatusError as exc:
                status, message = exc.status_code, _error_message(exc)
                if status in (400, 422) and "max_completion_tokens" in message:
                    raise _MaxTokensRejected(message) from exc
                if field and status in (400, 422) and (field in message or any(
                        w in message.lower() for w in ("unrecognized", "unexpected", "extra", "not permitted"))):
                    raise _FieldRejected(f"{status}: {message}") from exc
                if not (status in (408, 409, 429) or status >= 500):
                    raise self._translate(exc, what, 0, model) from exc
                error = exc
            except openai.APIError as exc:  # an answer the client could not read as what was asked
                raise self._not_a_completion(exc, what) from exc
            except (ValueError, TypeError, AttributeError, KeyError) as exc:  # JSON or UTF-8 that does not decode
                raise self._not_a_completion(exc, what) from exc
            if attempt >= self.max_retries:
                raise self._translate(error, what, attempt, model) from error
            last = self._translate(error, what, 0, model)
            pause = _retry_wait(error, attempt)
            if time.monotonic() + pause >= ends:
                raise self._late(what, allowed, stage, attempt, last, before_retry=True) from error
            time.sleep(pause)
            attempt += 1

    def _late(self, what: str, allowed: float, stage, attempt: int, last: LLMError | None,
              before_retry: bool = False) -> LLMError:
        url = self.base_url
        limit = (f"the {stage[0]} stage's {stage[1]:g} s ({STAGE_DEADLINE_ENV})"
                 if stage is not None and allowed < self.deadline else f"the {allowed:g} s request deadline")
        if before_retry:  # what the server said last is the reason
            n = f"{attempt + 1} attempts" if attempt else "1 attempt"
            return LLMError(f"OpenAI-compatible server at {url} gave no answer in {n} ({what}) and another would "
                            f"pass {limit}; the last answer: {last}")
        tries = f" in {attempt + 1} attempts" if attempt else ""
        before = f" (the last answer: {last})" if last is not None else ""
        if stage is not None and allowed < self.deadline:
            return LLMError(f"the {stage[0]} stage ran out of its {stage[1]:g} s ({STAGE_DEADLINE_ENV}) waiting for "
                            f"the OpenAI-compatible server at {url} ({what}){tries}{before}; nothing was kept")
        return LLMError(f"OpenAI-compatible server at {url} took longer than {allowed:g} s for one answer "
                        f"({what}){tries}{before}; nothing was kept")

    def _not_a_completion(self, error: BaseException, what: str = "chat completion") -> LLMError:
        detail = " ".join(str(error).split())[:160]
        return LLMError(f"server at {self.base_url} sent an answer that is not an OpenAI-compatible response "
                        f"({what}: {type(error).__name__}: {detail})")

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
            ids = [m.id for m in _within(min(self.deadline, 10.0), lambda: self._client.models.list()).data]
        except Exception:  # noqa: BLE001 - only used to word the error (a server that hangs here too: _Late)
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


def _retry_wait(error: Exception, attempt: int) -> float:
    """Seconds to wait before the next attempt: the server's Retry-After if it gives one (up to a minute), else
    0.5 s doubling up to 8 s."""
    response = getattr(error, "response", None)
    headers = getattr(response, "headers", None) or {}
    try:
        given = float(headers.get("retry-after-ms")) / 1000 if headers.get("retry-after-ms") else \
            float(headers.get("retry-after")) if headers.get("retry-after") else None
    except (TypeError, ValueError):
        given = None
    if given is not None and 0 <= given <= MAX_RETRY_WAIT_S:
        return given
    return min(8.0, 0.5 * 2 ** attempt)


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
