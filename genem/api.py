"""The Python API: ``GenEM(robot="mobile").generate("Nod your head")`` returns a :class:`Behaviour`."""

from __future__ import annotations

from pathlib import Path

from genem.llm import LLM, make_backend
from genem.pipeline.behaviour import Behaviour
from genem.pipeline.session import Session, StageEnd, StageStart
from genem.skills import SkillError, SkillLibrary
from genem.skills.preferences import Preferences


def open_library(library: SkillLibrary | str | Path | bool | None) -> SkillLibrary | None:
    """True: the user's library (GENEM_HOME or the user data folder); a path: that one; None/False: none."""
    if library is None or library is False:
        return None
    if isinstance(library, SkillLibrary):
        return library
    return SkillLibrary(None if library is True else library)


def default_strategy(backend: str) -> str:
    """Whole programs for remote models; for the small embedded model (and the null baseline) both
    value-choosing strategies, composition from the instruction's clauses and copy-and-adapt, the critic picking;
    replays play transcripts recorded under copy-and-adapt."""
    return {"openai": "write", "replay": "adapt"}.get(backend, "both")


class GenEM:
    """The GenEM pipeline for one robot: ``generate`` turns an instruction into a :class:`Behaviour` (the four
    agents, the critic, the simulator), ``feedback`` improves one.

    ``backend``: "local" (the embedded SmolLM2 through llama.cpp, or ``model``: a GGUF path), "openai" (any
    OpenAI-compatible server at ``base_url``, ``model`` a name), "replay" (a transcript) or "null" (the
    benchmarks' baseline), or an LLM object. ``strategy``: both, adapt, compose or write (default: both for the
    local model, write for a server). ``library``: the learned-skill library (True: the user's; a path; None).
    """

    def __init__(self, robot: str = "mobile", *, backend: str | LLM = "local", model: str | None = None,
                 mode: str = "modular", strategy: str | None = None, samples: int = 1, max_repairs: int = 3,
                 base_url: str | None = None, api_key: str | None = None, replay: str | Path | None = None,
                 record: str | Path | None = None, constrained: bool = True,
                 library: SkillLibrary | str | Path | bool | None = True, user: str | None = None):
        self.llm = backend if not isinstance(backend, str) else make_backend(
            backend, model=model, base_url=base_url, api_key=api_key, replay=replay, record=record)
        #: why the learned-skill library could not be used (the pipeline then runs without it), else None
        self.library_problem: str | None = None
        try:
            lib = open_library(library)
        except SkillError as e:
            lib, self.library_problem = None, str(e)
        self.session = Session(robot, self.llm, mode=mode, strategy=strategy or default_strategy(self.llm.name),
                               samples=samples, max_repairs=max_repairs, constrained=constrained,
                               library=lib,
                               preferences=Preferences(lib, user) if lib is not None else None)

    def generate(self, instruction: str, scenario: str | None = None, on_stage: StageEnd | None = None,
                 seed: int = 0, on_start: StageStart | None = None) -> Behaviour:
        """Make a behaviour from ``instruction`` and run it in ``scenario`` (default: the one that fits).
        ``on_start(stage)`` and ``on_stage(stage, round)`` report each stage as it begins and ends; ``seed`` 0
        decodes greedily. Never raises for bad input or a failed stage: check ``.ok``, ``.missing`` and
        ``.error`` of the result."""
        return self.session.generate(instruction, scenario, on_stage, seed, on_start=on_start)

    def feedback(self, behaviour: Behaviour, text: str, seed: int = 0) -> Behaviour:
        """A feedback round on ``behaviour`` (the paper's f_i); returns it with the round appended."""
        return self.session.feedback(behaviour, text, seed)
