"""One configuration story: built-in defaults, then a TOML file, then ``GENEM_*`` variables, then command-line
flags (each over the one before).

The file is ``GENEM_CONFIG`` or ``config.toml`` in the user's config folder (platformdirs), e.g.::

    backend = "openai"
    remote_model = "qwen2.5-coder-7b"
    base_url = "http://127.0.0.1:8080/v1"

Variables: ``GENEM_BACKEND``, ``GENEM_LOCAL_MODEL`` (a GGUF path for the local backend), ``GENEM_REMOTE_MODEL``
(a model name on an OpenAI-compatible server), ``GENEM_BASE_URL`` (or ``OPENAI_BASE_URL``), ``GENEM_STRATEGY``,
``GENEM_THREADS``, ``GENEM_REQUEST_DEADLINE`` (seconds a server may take for one answer), ``GENEM_STAGE_DEADLINE``
(seconds one stage may take, all its requests, retries and repairs together). ``GENEM_MODEL``, which meant a path for one backend and a name for the other, is still read:
as the local model if it names a ``.gguf`` file, as the remote model otherwise. ``genem config show`` prints every
value and where it came from. API keys are never read from the file (``OPENAI_API_KEY`` or ``--api-key``).
"""

from __future__ import annotations

import os
import tomllib
from pathlib import Path

from pydantic import BaseModel, ValidationError

BACKEND_NAMES = ("local", "openai", "replay", "null")
STRATEGY_NAMES = ("both", "adapt", "compose", "write")
ENV = {"backend": "GENEM_BACKEND", "local_model": "GENEM_LOCAL_MODEL", "remote_model": "GENEM_REMOTE_MODEL",
       "base_url": "GENEM_BASE_URL", "strategy": "GENEM_STRATEGY", "threads": "GENEM_THREADS",
       "request_deadline": "GENEM_REQUEST_DEADLINE", "stage_deadline": "GENEM_STAGE_DEADLINE"}


class ConfigError(ValueError):
    """A config file or variable that cannot be used (the message names the file, line or variable)."""


class Settings(BaseModel, extra="forbid"):
    backend: str = "local"
    local_model: str | None = None
    remote_model: str | None = None
    base_url: str | None = None
    strategy: str | None = None
    threads: int | None = None
    request_deadline: float | None = None  # seconds a server may take for one answer, however it sends it
    stage_deadline: float | None = None  # seconds one stage may take, all its requests and repairs (1800)

    def model_for(self, backend: str) -> str | None:
        """The model the named backend uses unless a flag names one."""
        return self.local_model if backend == "local" else self.remote_model if backend == "openai" else None


class Config(BaseModel):
    settings: Settings
    sources: dict[str, str]  # field -> "default", the file's path, or the variable's name
    path: Path


def config_path() -> Path:
    import platformdirs

    chosen = os.environ.get("GENEM_CONFIG")
    return Path(chosen) if chosen else Path(platformdirs.user_config_dir("genem", appauthor=False)) / "config.toml"


def load_config() -> Config:
    path = config_path()
    values: dict = {}
    sources = {name: "default" for name in Settings.model_fields}
    if path.is_file():
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except tomllib.TOMLDecodeError as e:
            raise ConfigError(f"{path}: {e}") from None  # tomllib names the line and column
        except (OSError, UnicodeDecodeError) as e:
            raise ConfigError(f"cannot read {path}: {e}") from None
        unknown = sorted(set(data) - set(Settings.model_fields))
        if unknown:
            raise ConfigError(f"{path}: unknown setting {', '.join(unknown)}; known: "
                              f"{', '.join(Settings.model_fields)}")
        values.update(data)
        sources.update({k: str(path) for k in data})
    legacy = os.environ.get("GENEM_MODEL")
    if legacy:
        key = "local_model" if legacy.lower().endswith(".gguf") else "remote_model"
        values[key], sources[key] = legacy, "GENEM_MODEL"
    if os.environ.get("OPENAI_BASE_URL"):
        values["base_url"], sources["base_url"] = os.environ["OPENAI_BASE_URL"], "OPENAI_BASE_URL"
    for field, var in ENV.items():
        if os.environ.get(var):
            values[field], sources[field] = os.environ[var], var
    try:
        settings = Settings(**values)
    except ValidationError as e:
        first = e.errors()[0]
        field = str(first["loc"][0])
        raise ConfigError(f"{sources.get(field, field)}: {field}: {first['msg']}") from None
    if settings.backend not in BACKEND_NAMES:
        raise ConfigError(f"{sources['backend']}: backend {settings.backend!r}; choose one of: "
                          f"{', '.join(BACKEND_NAMES)}")
    if settings.strategy is not None and settings.strategy not in STRATEGY_NAMES:
        raise ConfigError(f"{sources['strategy']}: strategy {settings.strategy!r}; choose one of: "
                          f"{', '.join(STRATEGY_NAMES)}")
    if settings.threads is not None and settings.threads < 1:
        raise ConfigError(f"{sources['threads']}: threads must be at least 1")
    for name in ("request_deadline", "stage_deadline"):
        value = getattr(settings, name)
        if value is not None and not 0 < value < 1e6:  # NaN fails this too
            raise ConfigError(f"{sources[name]}: {name} must be a positive number of seconds")
    return Config(settings=settings, sources=sources, path=path)


__all__ = ["Config", "ConfigError", "Settings", "config_path", "load_config"]
