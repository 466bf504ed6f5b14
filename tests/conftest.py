import textwrap

import pytest

from genem.execution import run_program


def behaviour(body: str, name: str = "behaviour", params: str = "") -> str:
    """Wrap statements into a valid behaviour program."""
    return f"def {name}({params}):\n    \"\"\"Test behaviour.\"\"\"\n" + textwrap.indent(textwrap.dedent(body), "    ")


@pytest.fixture(autouse=True)
def private_library(tmp_path_factory, monkeypatch):
    """Every test (and the CLI processes it starts) gets an empty learned-skill library of its own."""
    monkeypatch.setenv("GENEM_HOME", str(tmp_path_factory.mktemp("genem_home")))


@pytest.fixture(autouse=True, scope="session")
def private_cache(tmp_path_factory):
    """The embedding cache lives in a folder of the test session's own (shared by its tests, like a user's)."""
    import os

    os.environ["GENEM_CACHE_DIR"] = str(tmp_path_factory.mktemp("genem_cache"))
    # and no user's config file reaches the tests
    os.environ["GENEM_CONFIG"] = str(tmp_path_factory.mktemp("genem_config") / "config.toml")


@pytest.fixture
def run():
    def _run(body: str, robot: str = "mobile", scenario: str = "empty", **kw):
        return run_program(behaviour(body), robot, scenario, **kw)
    return _run
