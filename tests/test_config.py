"""One configuration story (genem/config.py): defaults, then the TOML file, then GENEM_* variables, then flags."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from genem.config import ConfigError, load_config


@pytest.fixture
def clean(monkeypatch, tmp_path):
    for var in ("GENEM_BACKEND", "GENEM_LOCAL_MODEL", "GENEM_REMOTE_MODEL", "GENEM_BASE_URL", "GENEM_STRATEGY",
                "GENEM_THREADS", "GENEM_MODEL", "OPENAI_BASE_URL"):
        monkeypatch.delenv(var, raising=False)
    path = tmp_path / "config.toml"
    monkeypatch.setenv("GENEM_CONFIG", str(path))
    return path


def test_file_then_variables_each_over_the_one_before(clean, monkeypatch):
    assert load_config().settings.backend == "local" and load_config().sources["backend"] == "default"
    clean.write_text('backend = "openai"\nremote_model = "big"\nbase_url = "http://127.0.0.1:8080/v1"\n')
    cfg = load_config()
    assert cfg.settings.backend == "openai" and cfg.settings.model_for("openai") == "big"
    assert cfg.sources["base_url"] == str(clean)
    monkeypatch.setenv("GENEM_BACKEND", "null")
    monkeypatch.setenv("GENEM_REMOTE_MODEL", "other")
    cfg = load_config()
    assert cfg.settings.backend == "null" and cfg.sources["backend"] == "GENEM_BACKEND"
    assert cfg.settings.remote_model == "other"


def test_the_old_genem_model_means_what_it_names(clean, monkeypatch):
    monkeypatch.setenv("GENEM_MODEL", "/models/x.gguf")
    s = load_config().settings
    assert s.model_for("local") == "/models/x.gguf" and s.model_for("openai") is None
    monkeypatch.setenv("GENEM_MODEL", "qwen2.5")
    s = load_config().settings
    assert s.model_for("openai") == "qwen2.5" and s.model_for("local") is None


@pytest.mark.parametrize("text, fragment", [
    ("backend = \n", "line 1"),
    ('backend = "telepathy"\n', "telepathy"),
    ('colour = "red"\n', "unknown setting colour"),
    ("threads = 0\n", "at least 1"),
])
def test_a_bad_file_is_one_clear_error(clean, text, fragment):
    clean.write_text(text)
    with pytest.raises(ConfigError, match=fragment):
        load_config()
    r = subprocess.run([sys.executable, "-m", "genem.cli", "config", "show"], capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 2 and fragment in r.stderr and "Traceback" not in r.stderr


def test_config_show_and_version(clean):
    clean.write_text('backend = "null"\n')
    r = subprocess.run([sys.executable, "-m", "genem.cli", "config", "show", "--json"], capture_output=True,
                       text=True, timeout=60)
    data = json.loads(r.stdout)
    assert data["settings"]["backend"] == "null" and data["sources"]["backend"] == str(clean)
    r = subprocess.run([sys.executable, "-m", "genem.cli", "--version"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.startswith("genem ")


def test_generate_takes_its_backend_from_the_config(clean, tmp_path):
    clean.write_text('backend = "null"\n')
    out = tmp_path / "b"
    r = subprocess.run([sys.executable, "-m", "genem.cli", "generate", "Beep twice.", "--out", str(out), "--json"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["backend"] == "null"


def test_an_unexpected_error_is_one_line_unless_verbose(monkeypatch, capsys):
    from genem import cli

    def boom():
        raise RuntimeError("the disk caught fire")

    monkeypatch.setattr(cli, "app", boom)
    monkeypatch.setattr(sys, "argv", ["genem", "run"])
    with pytest.raises(SystemExit) as e:
        cli.main()
    assert e.value.code == 1
    err = capsys.readouterr().err
    assert "the disk caught fire" in err and "Traceback" not in err and len(err.strip().splitlines()) <= 2
    monkeypatch.setattr(sys, "argv", ["genem", "--verbose", "run"])
    with pytest.raises(RuntimeError):
        cli.main()
