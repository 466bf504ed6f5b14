import textwrap

import pytest

from genem.execution import run_program


def behaviour(body: str, name: str = "behaviour", params: str = "") -> str:
    """Wrap statements into a valid behaviour program."""
    return f"def {name}({params}):\n    \"\"\"Test behaviour.\"\"\"\n" + textwrap.indent(textwrap.dedent(body), "    ")


@pytest.fixture
def run():
    def _run(body: str, robot: str = "mobile", scenario: str = "empty", **kw):
        return run_program(behaviour(body), robot, scenario, **kw)
    return _run
