"""The suites of ``genem bench``: the paper's experiments, measured so that they can fail.

* ``study1``: the paper's ten Study-1 behaviours (plus Acknowledge Stop and Teach), each robot, modular vs
  end-to-end; the behaviour check on the trajectory and DTW to the oracle animator's trajectory.
* ``generalize``: instructions no worked example or prompt was written for (genem/bench/generalize/), each
  with trajectory predicates; a dev half and a test half.
* ``table3``: composability (learned skills called by new behaviours), ``table4``: feedback kinds, each with
  the cases' own phrasing and a second phrasing no worked feedback was written against.

Honest by construction: a benchmark behaviour's own worked example is left out of every retrieval (examples,
assembler start values, feedback and edit shots) while it is measured, unless ``in_bank``; the oracle programs
are only the reference the trajectories are compared with. Every backend is run beside the null backend.
"""

from __future__ import annotations

import tempfile
import threading
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

from genem.api import GenEM
from genem.bench.cases import generalize_cases
from genem.bench.checks import run_check
from genem.bench.feedback import KINDS, feedback_cases, feedback_met
from genem.bench.predicates import evaluate
from genem.bench.runner import BenchError, Job
from genem.bench.samples import Sample, finish, oracle_dtw
from genem.llm import LLM, make_backend
from genem.oracle import BEHAVIOURS, performs
from genem.pipeline.behaviour import Behaviour
from genem.skills import SkillLibrary

STUDY1 = ("nod", "shake", "wake", "excuse", "recoverable", "unrecoverable", "acknowledge_walk", "follow",
          "approach", "attention")
STUDY1_EXTRA = ("acknowledge_stop", "teach")
SUITES = ("study1", "generalize", "table3", "table4", "retrieval", "speed", "foundations")
GENERATING = ("study1", "generalize", "table3", "table4")
LEARNED = ("nod_head", "eye_contact", "blink_lights", "look_around", "shake_head")
# Table 3: behaviour -> (instruction, scenario, the bank example(s) of that behaviour left out, check or None)
TABLE3 = {"acknowledge_walk": (BEHAVIOURS["acknowledge_walk"]["instruction"], "walk_by", ("acknowledge_walk",),
                               "acknowledge_walk"),
          "approach": (BEHAVIOURS["approach"]["instruction"], "come_here", ("approach",), "approach"),
          "confusion": ("Express that you are confused.", "empty", ("express_confusion",), None)}


@dataclass
class Options:
    suite: str
    robots: tuple[str, ...] = ("mobile", "quadruped")
    modes: tuple[str, ...] = ("modular", "end-to-end")
    samples: int = 1
    backend: str = "local"
    model: str | None = None
    base_url: str | None = None
    api_key: str | None = None
    in_bank: bool = False
    split: str | None = None  # generalize: dev, test or None (both)
    cases: tuple[str, ...] = ()  # only these behaviours / cases
    baseline: bool = True  # run the null backend beside ``backend``
    strategy: str | None = None  # code strategy (default: adapt for local, write for openai)

    def backends(self) -> list[str]:
        return [self.backend] + (["null"] if self.baseline and self.backend != "null" else [])


@dataclass
class Engines:
    """GenEM engines per thread and (backend, robot, mode, library); one local model for the whole run."""

    options: Options
    local: threading.local = field(default_factory=threading.local)
    _shared: dict = field(default_factory=dict)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def llm(self, backend: str) -> LLM:
        if backend in ("local", "null"):  # one model for every thread (it serialises its own calls)
            with self._lock:
                if backend not in self._shared:
                    self._shared[backend] = make_backend(backend, model=self.options.model)
                return self._shared[backend]
        return make_backend(backend, model=self.options.model, base_url=self.options.base_url,
                            api_key=self.options.api_key)

    def get(self, backend: str, robot: str, mode: str, library: SkillLibrary | None = None) -> GenEM:
        cache = self.local.__dict__.setdefault("engines", {})
        key = (backend, robot, mode, id(library))
        if key not in cache:
            strategy = self.options.strategy if backend == self.options.backend else None
            llm = self.llm(backend)
            cache[key] = GenEM(robot, backend=llm, mode=mode, library=library or False,
                               strategy=strategy or (("both" if self.options.strategy in (None, "write") else
                                                      self.options.strategy) if backend == "null" else None))
        return cache[key]


def _proto(o: Options, suite: str, backend: str, robot: str, mode: str, case: str, sample: int, **kw) -> Sample:
    model = o.model if backend != "null" else "null"
    return Sample(suite=suite, robot=robot, mode=mode, case=case, sample=sample, seed=sample, backend=backend,
                  model=model or "default", in_bank=o.in_bank if suite in ("study1", "table3", "table4") else False,
                  **kw)


def _generate(engine: GenEM, exclude: tuple[str, ...], instruction: str, scenario: str, seed: int) -> Behaviour:
    engine.session.exclude = exclude
    return engine.generate(instruction, scenario=scenario, seed=seed)


# --- study1 ----------------------------------------------------------------------------------------------------


def study1_jobs(o: Options, engines: Engines) -> list[Job]:
    names = o.cases or (*STUDY1, *STUDY1_EXTRA)
    unknown = [n for n in names if n not in BEHAVIOURS]
    if unknown:
        raise BenchError(f"unknown behaviour(s) {', '.join(unknown)}; choose from {', '.join(BEHAVIOURS)}")
    jobs = []
    for backend in o.backends():
        for robot in o.robots:
            for mode in o.modes:
                for name in names:
                    if not performs(robot, name):  # e.g. following a person on a robot that cannot drive
                        continue
                    for sample in range(o.samples):
                        proto = _proto(o, "study1", backend, robot, mode, name, sample)
                        jobs.append(Job(proto, _study1_run(o, engines, proto)))
    return jobs


def _study1_run(o: Options, engines: Engines, proto: Sample):
    def run() -> Sample:
        s = proto.model_copy(deep=True)
        info = BEHAVIOURS[s.case]
        started = time.perf_counter()
        engine = engines.get(s.backend, s.robot, s.mode)
        b = _generate(engine, () if s.in_bank else (s.case,), info["instruction"], info["scenario"], s.seed)
        s.model = engine.llm.model
        executed = b.ran and b.result is not None and b.result.ok
        check = run_check(s.case, b.result) if executed else None
        if b.result is not None and b.result.trajectory.t:
            s.dtw = round(oracle_dtw(s.robot, s.case, info["scenario"], b.result.trajectory), 4)
        return finish(s, b, check, started)

    return run


# --- generalize ------------------------------------------------------------------------------------------------


def generalize_jobs(o: Options, engines: Engines) -> list[Job]:
    cases = generalize_cases(o.split)
    if o.cases:
        unknown = sorted(set(o.cases) - {c.name for c in cases})
        if unknown:
            raise BenchError(f"unknown generalize case(s) {', '.join(unknown)}")
        cases = [c for c in cases if c.name in o.cases]
    jobs = []
    for backend in o.backends():
        for robot in o.robots:
            for mode in o.modes:
                for case in cases:
                    if robot not in case.robots:
                        continue
                    for sample in range(o.samples):
                        proto = _proto(o, "generalize", backend, robot, mode, case.name, sample, split=case.split,
                                       kind=case.kind)
                        jobs.append(Job(proto, _generalize_run(engines, proto, case)))
    return jobs


def _generalize_run(engines: Engines, proto: Sample, case):
    def run() -> Sample:
        s = proto.model_copy(deep=True)
        started = time.perf_counter()
        engine = engines.get(s.backend, s.robot, s.mode)
        b = _generate(engine, (), case.instruction, case.scenario, s.seed)
        s.model = engine.llm.model
        executed = b.ran and b.result is not None and b.result.ok
        check = evaluate(b.result, case.specs(s.robot), case.name) if executed else None
        return finish(s, b, check, started)

    return run


# --- table 3 ---------------------------------------------------------------------------------------------------


def learned_library(folder: str | Path) -> SkillLibrary:
    """A fresh library holding Table 3's learned skills (genem/bench/learned_skills/)."""
    lib = SkillLibrary(folder)
    for name in LEARNED:
        source = resources.files("genem.bench").joinpath("learned_skills", f"{name}.py").read_text(encoding="utf-8")
        lib.save(name, source, "quadruped")
    return lib


def table3_jobs(o: Options, engines: Engines) -> list[Job]:
    holder: dict = {}

    def library() -> SkillLibrary:
        with engines._lock:
            if "lib" not in holder:
                holder["tmp"] = tempfile.TemporaryDirectory(prefix="genem-table3-")
                holder["lib"] = learned_library(holder["tmp"].name)
            return holder["lib"]

    jobs = []
    for backend in o.backends():
        for name in o.cases or TABLE3:
            if name not in TABLE3:
                raise BenchError(f"unknown Table 3 behaviour {name!r}; choose from {', '.join(TABLE3)}")
            for sample in range(o.samples):
                proto = _proto(o, "table3", backend, "quadruped", "modular", name, sample)
                jobs.append(Job(proto, _table3_run(engines, proto, library)))
    return jobs


def _table3_run(engines: Engines, proto: Sample, library):
    def run() -> Sample:
        s = proto.model_copy(deep=True)
        instruction, scenario, examples, check_name = TABLE3[s.case]
        started = time.perf_counter()
        engine = engines.get(s.backend, "quadruped", "modular", library())
        b = _generate(engine, () if s.in_bank else examples, instruction, scenario, s.seed)
        s.model = engine.llm.model
        executed = b.ran and b.result is not None and b.result.ok
        check = run_check(check_name, b.result) if executed and check_name else None
        called = sorted({c["skill"] for c in (b.result.trace if b.result else []) if c.get("learned")})
        s.extra = {"learned_called": called}
        s = finish(s, b, check, started)
        if check_name is None:  # Confusion has no check: it counts as shown when a learned skill ran
            s.check = executed and bool(called)
        return s

    return run


# --- table 4 ---------------------------------------------------------------------------------------------------


PHRASINGS = {"bank": "feedback", "new": "feedback_new"}


def table4_jobs(o: Options, engines: Engines) -> list[Job]:
    cases = feedback_cases()
    jobs = []
    for backend in o.backends():
        for behaviour in o.cases or cases:
            if behaviour not in cases:
                raise BenchError(f"unknown Table 4 behaviour {behaviour!r}; choose from {', '.join(cases)}")
            for sample in range(o.samples):
                protos = [_proto(o, "table4", backend, "mobile", "modular", behaviour, sample, kind=kind,
                                 phrasing=ph) for kind in KINDS for ph in PHRASINGS]
                jobs.append(Job(protos[0], _table4_run(engines, protos), keys=[p.key() for p in protos]))
    return jobs


def _table4_run(engines: Engines, protos: list[Sample]):
    """One generation of the behaviour, then each feedback (kind x phrasing) on a copy of it."""

    def run() -> list[Sample]:
        first_proto = protos[0]
        behaviour = first_proto.case
        info = BEHAVIOURS[behaviour]
        engine = engines.get(first_proto.backend, "mobile", "modular")
        started = time.perf_counter()
        first = _generate(engine, () if first_proto.in_bank else (behaviour,), info["instruction"],
                          info["scenario"], first_proto.seed)
        gen_seconds = time.perf_counter() - started
        out = []
        for proto in protos:
            s = proto.model_copy(deep=True)
            s.model = engine.llm.model
            case = feedback_cases()[behaviour][s.kind]
            text = case[PHRASINGS[s.phrasing]]
            t0 = time.perf_counter()
            if not (first.ran and first.result is not None and first.result.ok):
                s.error = f"the behaviour itself failed: {first.record.last.error}"
                s.seconds = round(gen_seconds, 2)
                out.append(s)
                continue
            b = Behaviour(first.record.model_copy(deep=True), first.result)
            after = engine.feedback(b, text, seed=s.seed)
            rnd = after.record.rounds[-1]
            executed = bool(after.ran and after.result is not None and after.result.ok)
            met = executed and feedback_met(case, after.result.trace, first.result.trace)
            s = finish(s, after, None, t0)
            s.check = bool(met)
            s.executed = executed
            s.extra = {"feedback": text, "redo": (rnd.plan or {}).get("redo"), "edits": rnd.edits,
                       "already": feedback_met(case, first.result.trace, first.result.trace)}
            out.append(s)
        return out

    return run


JOBS = {"study1": study1_jobs, "generalize": generalize_jobs, "table3": table3_jobs, "table4": table4_jobs}

__all__ = ["GENERATING", "JOBS", "Engines", "Options", "STUDY1", "STUDY1_EXTRA", "SUITES", "TABLE3"]
