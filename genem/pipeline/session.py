"""The session: chains the agents, checks and dry-runs the code, repairs it, keeps the best candidate.

Modular mode (the paper's GenEM): instruction agent -> procedure agent -> code agent. End-to-end mode (the
paper's ablation): one call from instruction to code with the same examples. Each candidate program is
validated and run in the simulator; validation or run errors go back to the code agent (at most
``max_repairs`` times); with ``samples`` > 1 the critic's best candidate is kept.
"""

from __future__ import annotations

import ast
import time
from typing import Callable
from dataclasses import dataclass, field

from genem.execution import Limits, ProgramRejected, run_program, validate
from genem.execution.errors import ProgramError
from genem.execution.runner import RunResult
from genem.llm.base import LLM, LLMError, Message, begin_stage, end_stage
from genem.pipeline import codegen, end_to_end, instruction, procedure
from genem.pipeline import feedback as feedback_agent
from genem.pipeline.agent import StageFailed, StageRecord, ask
from genem.pipeline.behaviour import (Behaviour, BehaviourRecord, Candidate, CodeAttempt, Round, code_diff,
                                     current_round, run_summary)
from genem.pipeline.codegen import CodeTask
from genem.pipeline.critic import critique
from genem.pipeline.edits import Edit, EditError, EditPlan, apply_edits, learned_uses
from genem.pipeline.assemble import behaviour_name
from genem.pipeline.compose import Composer
from genem.skills.library import callable_code
from genem.pipeline.grounding import Grounding, ground
from genem.pipeline.examples import Example, RobotExample, load_examples
from genem.pipeline.grammars import code_grammar, instruction_grammar, procedure_grammar
from genem.pipeline.parsing import HumanExpression, RobotProcedure
from genem.pipeline.prompts import fill
from genem.pipeline.retrieval import ExampleIndex, TextIndex
from genem.robots.description import RobotDescription, Skill
from genem.robots.motifs import motif_code, motif_skills
from genem.skills import LearnedSkill, SkillLibrary
from genem.skills.preferences import Preferences
from genem.robots import load_robot
from genem.sim.scenarios import ScenarioError, check_scenario

MODES = ("modular", "end-to-end")
MAX_FEEDBACK_ROUNDS = 10
MAX_INSTRUCTION_CHARS = 2000
# How much the model's own h_exp and r_exp count in retrieval next to the instruction (1.0): a small model's
# reasoning rambles, so it only breaks ties between examples the instruction ranks alike.
StageStart = Callable[[str], None]  # a stage begins: "instruction", "procedure" or "code"
StageEnd = Callable[[str, Round], None]  # a stage ended; its output is in the round
H_WEIGHT = 0.25
R_WEIGHT = 0.1
SAMPLE_TEMPERATURE = 0.7  # for every sample but the first, which is greedy


class BadInstruction(ValueError):
    pass


def capabilities(robot: RobotDescription, learned: list[LearnedSkill], motifs: list[Skill] = (),
                 refused: set[str] | frozenset[str] = frozenset()) -> str:
    """The procedure agent's capability text: the robot's own skills, the expressive motifs and learned skills
    offered, and what the instruction rules out."""
    text = robot.capability_text()
    if motifs:
        text += "Expressive motifs (small behaviours, callable like skills):\n" + "".join(
            f"- {s.name}: {s.doc}\n" for s in motifs)
    if learned:
        text += "Learned skills (behaviours made before, callable like skills):\n" + "".join(
            f"- {s.name}: {s.doc}\n" for s in learned)
    if refused:
        text += "Not allowed in this behaviour: " + ", ".join(sorted(refused)) + "\n"
    return text


def api_listing(robot: RobotDescription, learned: list[LearnedSkill]) -> str:
    """The code agent's API: the robot's skills, then the learned skills offered, as typed stubs."""
    text = robot.api_listing()
    if learned:
        text += "\n# --- learned skills ---\n" + "\n\n".join(s.as_skill().listing() for s in learned) + "\n"
    return text


class MotifIndex:
    """Ranks the robot's motifs by relevance to a query (BM25 over name and docstring line)."""

    def __init__(self, motifs: list[Skill]):
        self.motifs = motifs
        self.index = TextIndex(f"{m.name.replace('_', ' ')} {m.doc}" for m in motifs) if motifs else None

    def rank(self, query: str, k: int, refused: set[str] | frozenset[str] = frozenset(),
             uses: dict[str, set[str]] | None = None) -> list[Skill]:
        allowed = [i for i, m in enumerate(self.motifs) if not ((uses or {}).get(m.name, set()) & set(refused))]
        if self.index is None or not allowed:
            return []
        scores = self.index.scores(query)
        best = sorted(allowed, key=lambda i: (-scores[i], i))[:k]
        return [self.motifs[i] for i in best if scores[i] > 0]


class LearnedIndex:
    """Ranks learned skills by relevance (as the examples are ranked) when there are more than a prompt holds."""

    def __init__(self, skills: list[LearnedSkill]):
        self.skills = skills
        self.index = TextIndex(f"{s.name.replace('_', ' ')} {s.doc} {s.instruction}" for s in skills) \
            if skills else None

    def rank(self, query: str, k: int) -> list[LearnedSkill]:
        if len(self.skills) <= k or self.index is None:
            return list(self.skills)
        scores = self.index.scores(query)
        order = sorted(range(len(self.skills)), key=lambda i: (-scores[i], i))[:k]
        return [self.skills[i] for i in sorted(order)]





def _timed(on_start: StageStart | None) -> StageStart:
    """``on_start`` that also starts each stage's clock (genem.llm.base: GENEM_STAGE_DEADLINE)."""
    if getattr(on_start, "timed", False):
        return on_start

    def start(stage: str) -> None:
        begin_stage(stage)
        if on_start is not None:
            on_start(stage)

    start.timed = True  # type: ignore[attr-defined]
    return start


def _backend_failed(e: StageFailed) -> bool:
    """Whether the backend failed (unreachable server, missing model) rather than answered unusably: that
    ends the round with the backend's message instead of being worked around."""
    return isinstance(e.__cause__, LLMError)


def check_instruction(text: str) -> str:
    text = (text or "").strip()
    if not text:
        raise BadInstruction("the instruction is empty")
    if len(text) > MAX_INSTRUCTION_CHARS:
        raise BadInstruction(f"the instruction is {len(text)} characters long; at most {MAX_INSTRUCTION_CHARS}")
    return text


@dataclass
class Session:
    robot_name: str
    llm: LLM
    mode: str = "modular"
    strategy: str = "adapt"
    samples: int = 1
    max_repairs: int = 3
    k: int = 3
    constrained: bool = True
    exclude: tuple[str, ...] = ()  # example names to leave out (leave-one-out benchmarks)
    limits: Limits = field(default_factory=Limits)
    examples: list[Example] | None = None
    library: SkillLibrary | None = None  # learned skills offered to the agents and callable by the code
    skill_budget: int = 5  # at most this many learned skills in a prompt: the most relevant ones
    # motifs offered to the procedure agent (the most relevant ones). 0 by default: measured with the 135M model,
    # they lengthened the procedure prompt (1,106 -> 1,399 tokens) and an assembled candidate cost a 36 s values
    # call, while the model named none of them in its procedures; composition from the instruction's clauses
    # (compose) uses them instead. A capable model can be given some with Session(motif_budget=k).
    motif_budget: int = 0
    preferences: Preferences | None = None  # the user's remembered preferences, told to every agent

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f"unknown mode {self.mode!r}; choose one of: {', '.join(MODES)}")
        if self.strategy not in codegen.STRATEGIES:
            raise ValueError(f"unknown code strategy {self.strategy!r}; choose one of: {', '.join(codegen.STRATEGIES)}")
        self.robot = load_robot(self.robot_name)
        check = getattr(self.llm, "check_grammar", None)
        if check is not None and self.constrained:
            # a malformed grammar would only fail inside the first generation: check them all now
            for text in (instruction_grammar(), procedure_grammar(self.robot.skill_names), code_grammar(self.robot)):
                check(text)
        self.learned = self.library.list(self.robot.name) if self.library else []
        self.learned_index = LearnedIndex(self.learned)
        own = {s.name for s in self.learned}  # a learned skill of the same name overrides a built-in motif
        self.motifs = [m for m in motif_skills(self.robot.name) if m.name not in own]
        self.learned_code = callable_code(self.robot.name, self.library)
        self.motif_index = MotifIndex(self.motifs)
        self.motif_uses = learned_uses(self.learned_code, self.robot)
        self.composer = Composer(self.robot, self.motifs, self.motif_uses)
        self._stripped: dict[frozenset[str], dict[str, str]] = {}  # ruled-out skills -> motifs without them
        self.notes = ("\n" + self.preferences.prompt_text()) if self.preferences and self.preferences.list() else ""
        bank = [e for e in (self.examples or load_examples()) if self.robot.name in e.robots]
        self.by_instruction = ExampleIndex(bank)
        self.by_robot = ExampleIndex(bank, robot=self.robot.name, with_procedure=True)

    # --- public --------------------------------------------------------------------------------------------

    def generate(self, text: str, scenario: str | None = None, on_stage: StageEnd | None = None, seed: int = 0,
                 on_start: StageStart | None = None) -> Behaviour:
        """Run the pipeline on an instruction; always returns a Behaviour (check ``.ok`` and ``.error``).

        ``on_start(stage)`` is called as each agent's stage begins ("instruction", "procedure", "code"),
        ``on_stage(stage, round)`` as each ends with its output in the round ("grounding" too). ``seed`` 0
        decodes greedily (repeatable); another seed samples at SAMPLE_TEMPERATURE."""
        self._on_start = _timed(on_start)
        self._seed = seed
        self._temperature = 0.0 if seed == 0 else SAMPLE_TEMPERATURE
        record = BehaviourRecord(instruction=text or "", robot=self.robot.name, scenario=scenario, mode=self.mode,
                                 strategy=self.strategy, backend=self.llm.name, model=self.llm.model,
                                 base_url=getattr(self.llm, "base_url", None), seed=seed)
        rnd = Round(index=0, text=text or "")
        record.rounds.append(rnd)
        started = time.perf_counter()
        result = None
        try:
            text = check_instruction(text)
            if scenario is not None:
                try:
                    check_scenario(scenario)  # a built-in name, or a user's scenario file
                except (KeyError, ScenarioError) as e:
                    raise BadInstruction(str(e.args[0]) if isinstance(e, KeyError) else str(e)) from None
            result = self._round(rnd, text, scenario, record, on_stage or (lambda *a: None))
        except BadInstruction as e:
            rnd.error, rnd.error_kind = str(e), "input"
        except StageFailed as e:
            rnd.stages[e.record.agent] = e.record
            rnd.error, rnd.error_kind = str(e), "llm"
        finally:
            end_stage()
        rnd.seconds = round(time.perf_counter() - started, 3)
        return self._own(Behaviour(record, result))

    def _own(self, behaviour: Behaviour) -> Behaviour:
        behaviour.session = self
        behaviour.library = self.library
        return behaviour

    def feedback(self, behaviour: Behaviour, text: str, seed: int = 0) -> Behaviour:
        """One feedback round: the feedback agent decides whether to redo the procedure and the code or the code
        alone; those stages rerun, the code is checked and run, and the round is appended to the record."""
        self._seed, self._temperature = seed, (0.0 if seed == 0 else SAMPLE_TEMPERATURE)
        self._on_start = _timed(getattr(self, "_on_start", None))
        record = behaviour.record
        prev = current_round(record)
        rnd = Round(index=len(record.rounds), kind="feedback", text=text or "")
        started = time.perf_counter()
        result = None
        try:
            text = check_instruction(text)
            if sum(r.kind == "feedback" and r.ok for r in record.rounds) >= MAX_FEEDBACK_ROUNDS:  # failed ones do not count
                raise BadInstruction(f"at most {MAX_FEEDBACK_ROUNDS} feedback rounds; undo one or start anew")
            if prev is None or prev.code is None:
                raise BadInstruction("the behaviour has no working program to give feedback on")
            record.rounds.append(rnd)
            result = self._feedback_round(rnd, prev, record, text)
            if rnd.ok and self.preferences is not None:
                learned = self.preferences.record(text, self.robot.name)
                rnd.preference = learned.note if learned else None
        except BadInstruction as e:
            rnd.error, rnd.error_kind = str(e), "input"
            return self._own(Behaviour(record, behaviour.result, failed=rnd))
        except StageFailed as e:
            rnd.stages[e.record.agent] = e.record
            rnd.error, rnd.error_kind = str(e), "llm"
            partial = getattr(e, "candidate", None)
            if partial is not None and not rnd.candidates:  # what the code stage tried before the answer failed
                partial.ok, rnd.candidates, rnd.chosen = False, [partial], 0
        finally:
            end_stage()
        rnd.seconds = round(time.perf_counter() - started, 3)
        return self._own(Behaviour(record, result if result is not None else behaviour.result))

    def _feedback_round(self, rnd: Round, prev: Round, record: BehaviourRecord, text: str) -> RunResult | None:
        r_exp = (prev.r or {}).get("r_exp", "")
        begin_stage("feedback")
        try:
            plan, rnd.stages["feedback"] = feedback_agent.run(self.llm, record.instruction, r_exp, text,
                                                              robot=self.robot.name, constrained=self.constrained,
                                                              seed=self._seed, exclude=tuple(self.exclude))
        except StageFailed as e:
            if _backend_failed(e):
                raise
            # no usable answer: the change is the feedback as written, made in the code (its stated values and
            # prohibitions are grounded below, as for any round)
            rnd.stages["feedback"] = e.record
            plan = feedback_agent.FeedbackPlan(f_cot="(the feedback agent gave no usable answer: the change is the "
                                                     "feedback as written)", f_hat=text, redo="code")
        rnd.plan = plan.model_dump()
        change = plan.f_hat
        r = RobotProcedure(**prev.r) if prev.r else None
        if plan.redo == "procedure" and self.mode == "modular" and prev.h:
            begin_stage("procedure")
            h = HumanExpression(**prev.h)
            ex = self.by_robot.rank([(record.instruction, 1.0), (text, 1.0)], self.k, set(self.exclude))
            offered = self.learned_index.rank(f"{record.instruction} {text}", self.skill_budget)
            r, rnd.stages["procedure"] = procedure.run(self.llm, record.instruction, h, self.robot, ex,
                                                       skill_names=self.robot.skill_names + [s.name for s in offered],
                                                       capabilities=capabilities(self.robot, offered),
                                                       constrained=self.constrained, revise=(r_exp, change),
                                                       notes=self.notes, seed=self._seed,
                                                       temperature=self._temperature)
        rnd.h, rnd.r = prev.h, (r.model_dump() if r else None)
        begin_stage("code")
        said = ground(text, self.robot)  # feedback states values and prohibitions too ("use blue", "no sounds")
        rnd.grounding = said.model_dump()
        refused = set(prev.refused)  # (a prohibition in feedback is carried out as a `remove` edit)
        chosen = prev.candidates[prev.chosen] if prev.chosen is not None else None
        example = self._adapted_example(record, prev, chosen)
        if self.strategy != "write" and example is not None:
            cand, result = self._revise_adapted(rnd, prev, record, example, plan.redo, text, change, r, refused)
        else:
            examples = self.by_robot.rank([(record.instruction, 1.0), (text, 1.0)], 2, set(self.exclude))
            offered = self.learned_index.rank(f"{record.instruction} {text}", self.skill_budget)
            messages = codegen.write_messages(record.instruction, HumanExpression(**prev.h) if prev.h else None, r,
                                              self.robot, examples, api=api_listing(self.robot, offered),
                                              revise=(prev.code, change))
            task = codegen.write_task(messages, self.robot, learned=[s.as_skill() for s in offered],
                                      constrained=self.constrained)
            cand, result = self._candidate(0, task, record.scenario or "empty", seed=self._seed * 1000,
                                           refused=refused)
        cand.critique = critique(result, r.skills if r else [], said)
        rnd.missing = cand.critique.shortfalls(refused) if cand.ok else []
        rnd.candidates, rnd.chosen = [cand], 0
        rnd.stages[cand.attempts[-1].stage.agent if cand.attempts else "codegen"] = cand.attempts[-1].stage
        rnd.code, rnd.ok = cand.code, cand.ok
        rnd.refused = sorted(refused) if cand.ok else list(prev.refused)
        rnd.diff = code_diff(prev.code, cand.code or "", prev.index, rnd.index)
        if not cand.ok:
            rnd.error, rnd.error_kind = "the changed program did not pass the checks", "code"
        if result is not None:
            rnd.run = run_summary(result)
        return result

    def _revise_adapted(self, rnd: Round, prev: Round, record: BehaviourRecord, example: Example, redo: str,
                        text: str, change: str, r: RobotProcedure | None, refused: set[str]):
        """Feedback on a copied-and-adapted program: a structural change is asked for as an edit; "keep" (or a
        change of manner) re-chooses the parameter values. ``refused`` grows with what a ``remove`` rules out."""
        scenario, seed = record.scenario or "empty", self._seed * 1000
        cand = result = None
        try:
            task = codegen.edit_task(record.instruction, text, change, prev.code, example.name, self.robot,
                                     learned=self._callable(prev.code), refused=refused,
                                     constrained=self.constrained,
                                     exclude=tuple(self.exclude)) if redo == "procedure" else None
        except EditError:  # nothing in the program to edit (it performs no actions): values only
            task = None
        if task is not None:
            cand, result = self._candidate(0, task, scenario, seed=seed, refused=refused)
            plan_edits = self._edits_of(cand)
            if plan_edits is not None:
                rnd.edits = [e.text() for e in plan_edits.edits]
                refused |= plan_edits.refused(self.robot)
            if cand.ok and cand.code == prev.code:  # "keep": only how things are done changes
                cand = None
        if cand is None:
            signatures = {lc.name: lc.signature for lc in self._callable(prev.code)}
            current = validate(prev.code, self.robot, name=example.name, learned=signatures).params
            task = codegen.adapt_task(f"{record.instruction} ({text})", r, example, self.robot,
                                      constrained=self.constrained, revise=(current, change), code=prev.code,
                                      learned=signatures, grounding=ground(text, self.robot))
            cand, result = self._candidate(0, task, scenario, seed=seed, refused=refused)
        return cand, result

    def _adapted_example(self, record: BehaviourRecord, prev: Round, chosen: Candidate | None) -> Example | None:
        """The worked example the current program was adapted from; an assembled program (or one whose example
        is no longer in the bank) is its own example."""
        if chosen is None or not chosen.example or prev.code is None:
            return None
        found = next((e for e in self.by_robot.examples if e.name == chosen.example), None)
        if found is not None and not chosen.assembled:
            return found
        r, h = prev.r or {}, prev.h or {}
        return Example(name=chosen.example, instruction=record.instruction, scenario=record.scenario or "empty",
                       h_cot=h.get("h_cot", ""), h_exp=h.get("h_exp", ""),
                       robots={self.robot.name: RobotExample(r_cot=r.get("r_cot", ""), r_exp=r.get("r_exp", ""),
                                                            code=prev.code)})

    @staticmethod
    def _edits_of(cand: Candidate) -> EditPlan | None:
        """The edits of the candidate's last answer that the model gave (not a fallback)."""
        for attempt in reversed(cand.attempts):
            if attempt.stage.parsed and "edits" in attempt.stage.parsed:
                return EditPlan(**attempt.stage.parsed)
        return None

    # --- stages --------------------------------------------------------------------------------------------

    def _round(self, rnd: Round, text: str, scenario: str | None, record: BehaviourRecord, on_stage):
        exclude = set(self.exclude)
        h = r = None
        grounding = ground(text, self.robot)
        refused = grounding.refused(self.robot)
        rnd.grounding = grounding.model_dump()
        rnd.refused = sorted(refused)
        on_stage("grounding", rnd)
        motifs: list[Skill] = []
        if self.mode == "modular":
            self._on_start("instruction")
            ex = self.by_instruction.rank(text, self.k, exclude)
            rnd.retrieved["instruction"] = [e.name for e in ex]
            try:
                h, rnd.stages["instruction"] = instruction.run(self.llm, text, ex, constrained=self.constrained,
                                                              notes=self.notes, seed=self._seed,
                                                              temperature=self._temperature)
            except StageFailed as e:  # recorded; the code stage goes on from the instruction alone
                if _backend_failed(e):
                    raise
                rnd.stages["instruction"] = e.record
            if h is not None:
                rnd.h = h.model_dump()
                on_stage("instruction", rnd)
                ex = self.by_robot.rank([(text, 1.0), (h.h_exp, H_WEIGHT)], self.k, exclude)
                rnd.retrieved["procedure"] = [e.name for e in ex]
                offered = self.learned_index.rank(f"{text} {h.h_exp}", self.skill_budget)
                rnd.retrieved["learned"] = [s.name for s in offered]
                motifs = self.motif_index.rank(f"{text} {h.h_exp}", self.motif_budget, refused, self.motif_uses)
                rnd.retrieved["motifs"] = [m.name for m in motifs]
                names = [n for n in self.robot.skill_names if n not in refused]
                self._on_start("procedure")
                try:
                    r, rnd.stages["procedure"] = procedure.run(
                        self.llm, text, h, self.robot, ex, skill_names=names + [m.name for m in motifs]
                        + [s.name for s in offered], capabilities=capabilities(self.robot, offered, motifs, refused),
                        constrained=self.constrained, notes=self.notes, seed=self._seed,
                        temperature=self._temperature)
                except StageFailed as e:
                    if _backend_failed(e):
                        raise
                    rnd.stages["procedure"] = e.record
            if r is not None:
                rnd.r = r.model_dump()
                on_stage("procedure", rnd)
            query = [(text, 1.0)] + ([(h.h_exp, H_WEIGHT)] if h else []) + ([(r.r_exp, R_WEIGHT)] if r else [])
        else:
            query = [(text, 1.0)]
        self._on_start("code")
        pool = max(self.samples, 2)
        code_examples = self.by_robot.rank(query, pool, exclude) if self.mode == "modular" else \
            self.by_instruction.rank(query, pool, exclude)
        rnd.retrieved["codegen"] = [e.name for e in code_examples]
        scenario = scenario or code_examples[0].scenario
        record.scenario = scenario
        wanted = r.skills if r is not None else []
        # copy-and-adapt never calls a learned skill or motif the procedure chose: assemble a candidate from the
        # steps too
        values_based = self.strategy in ("adapt", "compose", "both")
        learned_named = [s for s in [*self.learned, *motifs] if s.name in wanted] if values_based else []
        kinds = ["adapt"] * (self.samples if self.strategy != "compose" else 0)
        kinds += ["assembled"] if learned_named else []
        steps = self.composer.plan(text, self._allowed_motifs(refused))  # the instruction's clauses, read once
        composed = self._compose(text, refused, steps) if self.strategy in ("compose", "both") else None
        # what the critic looks for in every candidate: the motif each imperative clause reads as. (Measured on the
        # generalize dev half with the null backend: looking for them in social situations too, not only in
        # commands, took the check from 16/20 to 19/20 on the mobile robot and 15/18 to 16/18 on the quadruped.)
        clause_skills = [m.name for _, m, _ in steps]
        kinds += ["composed"] if composed is not None else []
        if not kinds:  # compose found no clause to act on: copy-and-adapt after all
            kinds = ["adapt"]
        best: tuple[float, int, RunResult | None] | None = None
        for i, kind in enumerate(kinds):
            assembled = kind == "assembled"
            if kind == "composed":
                task = codegen.compose_task(text, r, *composed, constrained=self.constrained, robot=self.robot,
                                            callable_skills={m.name: m for m in self.composer.all_motifs},
                                            agent="end_to_end" if self.mode == "end-to-end" else "codegen")
            elif assembled:
                task = codegen.assemble_task(text, r, self.robot, [s.as_skill() for s in self.learned] + self.motifs,
                                             constrained=self.constrained, exclude=tuple(self.exclude),
                                             grounding=grounding, expose=frozenset(m.name for m in self.motifs))
            else:
                task = self._task(text, h, r, code_examples, i, grounding, refused)
            try:
                cand, result = self._candidate(i, task, scenario, seed=self._seed * 1000 + i, refused=refused)
            except StageFailed as e:  # this candidate's answers were unusable; others may still work
                if _backend_failed(e):
                    raise
                cand = getattr(e, "candidate", None) or Candidate(
                    index=i, example=task.example, attempts=[CodeAttempt(code=None, stage=e.record)])
                cand.ok, result = False, None
            cand.assembled, cand.composed = assembled, kind == "composed"
            cand.critique = critique(result, wanted, grounding, clause_skills,
                                     conditional=kind == "composed" and any(g.only_if_near_m for _, _, g in steps),
                                     branched=kind == "composed" and any(g.when for _, _, g in steps))
            rnd.candidates.append(cand)
            # on a tie the composed candidate wins: it is built from the instruction's own clauses, not a copy
            if best is None or cand.critique.score > best[0] or (cand.critique.score == best[0] and cand.composed):
                best = (cand.critique.score, i, result)
        assert best is not None
        rnd.chosen = best[1]
        chosen = rnd.candidates[best[1]]
        rnd.code, rnd.ok = chosen.code, chosen.ok
        rnd.missing = chosen.critique.shortfalls(refused) if chosen.ok and chosen.critique else []
        asked = [a.stage for a in chosen.attempts if a.stage.agent != "fallback"]
        if asked:
            rnd.stages[asked[-1].agent] = asked[-1]
        on_stage("code", rnd)
        if not chosen.ok:  # the reasons of the last attempt that had any (a later answer may have been unusable)
            last = next((a for a in reversed(chosen.attempts) if a.errors), None)
            rnd.error_kind = "code"
            rnd.error = "no candidate program passed the checks" + (
                f": {'; '.join(str(e) for e in last.errors)}" if last and last.errors else "")
        result = best[2]
        if result is not None:
            rnd.run = run_summary(result)
        return result

    def _task(self, text, h, r, examples: list[Example], i: int, grounding: Grounding | None = None,
              refused: set[str] | frozenset[str] = frozenset()) -> CodeTask:
        if self.strategy != "write":
            example = examples[i % len(examples)]
            code = self._without(example.robots[self.robot.name].code, example.name, refused)
            if self.mode == "end-to-end":
                return codegen.adapt_task(text, None, example, self.robot, constrained=self.constrained,
                                          agent="end_to_end", grounding=grounding, code=code)
            return codegen.adapt_task(text, r, example, self.robot, constrained=self.constrained,
                                      grounding=grounding, code=code)
        if self.mode == "end-to-end":
            ordered = examples[i % len(examples):] + examples[:i % len(examples)]
            return end_to_end.task(text, self.robot, ordered, self.strategy, constrained=self.constrained)
        offered = self.learned_index.rank(f"{text} {h.h_exp if h else ''} {r.r_exp if r else ''}", self.skill_budget)
        messages = codegen.write_messages(text, h, r, self.robot, examples[:2], api=api_listing(self.robot, offered))
        return codegen.write_task(messages, self.robot, learned=[s.as_skill() for s in offered],
                                  constrained=self.constrained)

    def _allowed_motifs(self, refused: set[str]) -> set[str]:
        """The motifs the composer may pick: those that use nothing ``refused``, and those that use it only in
        passing (``_stripped_motifs``)."""
        return {m.name for m in self.composer.all_motifs if m.name not in refused
                and not (self.motif_uses.get(m.name, set()) & refused)} | set(self._stripped_motifs(refused))

    def _stripped_motifs(self, refused: set[str] | frozenset[str]) -> dict[str, str]:
        """Motifs that use a ruled-out capability only in passing ("wake up" brightens the light as the head
        rises; the instruction says "with your lights off"): by name, the motif's code with those calls removed, as
        ``remove`` feedback removes them, to define in the composed program (its own function wins). A motif that
        calls other motifs, or that no longer does anything but perceive and wait, is left out."""
        key = frozenset(refused)
        if key not in self._stripped:
            out: dict[str, str] = {}
            names = {lc.name for lc in self.learned_code}  # motifs and learned skills (the composer also picks skills)
            pickable = {m.name for m in self.composer.all_motifs}
            acting = {s.name for s in self.robot.skills if s.group != "perception"} - key
            for lc in self.learned_code if key else []:
                if lc.name not in pickable or not (self.motif_uses.get(lc.name, set()) & key):
                    continue
                code = self._without(lc.source, lc.name, key)
                calls = {n.func.id for n in ast.walk(ast.parse(code))
                         if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)}
                if code != lc.source and not calls & (key | names) and calls & acting:
                    out[lc.name] = code
            self._stripped[key] = out
        return self._stripped[key]

    def _compose(self, text: str, refused: set[str], steps=None):
        """The compose strategy's program for ``text`` (genem.pipeline.compose), or None if no clause acts; a
        motif it uses without a ruled-out capability is defined after the behaviour function, stripped."""
        allowed = self._allowed_motifs(refused)
        name = behaviour_name(text, self.robot, {s.name for s in self.composer.all_motifs}
                              | {e.name for e in self.by_robot.examples})
        made = self.composer.compose(text, allowed, name, steps)
        if made is None:
            return None
        source, *rest = made
        used = {n.func.id for n in ast.walk(ast.parse(source)) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)}
        stripped = self._stripped_motifs(refused)
        extra = [stripped[n] for n in sorted(used & set(stripped))]
        return (name, "\n\n".join([source.rstrip("\n"), *(c.rstrip("\n") for c in extra)]) + "\n", *rest)

    def _callable(self, code: str) -> list:
        """The learned skills and motifs a program can call: all but those it defines itself (its own function of
        the same name wins, as when it runs)."""
        own = {n.name for n in ast.parse(code).body if isinstance(n, ast.FunctionDef)}
        return [lc for lc in self.learned_code if lc.name not in own]

    def _without(self, code: str, entry: str, refused: set[str] | frozenset[str]) -> str:
        """An example's program with the calls of skills the instruction rules out removed (as ``remove``
        feedback would); the program unchanged when that is not possible."""
        groups = sorted({s.group for s in self.robot.skills if s.name in refused})
        if not groups:
            return code
        uses = learned_uses(self._callable(code), self.robot)
        for group in groups:
            try:
                code, _ = apply_edits(code, [Edit(op="remove", capability=group)], self.robot, entry, uses)
            except EditError:
                continue
        return code

    def _candidate(self, index: int, task: CodeTask, scenario: str, seed: int,
                   refused: set[str] | frozenset[str] = frozenset()) -> tuple[Candidate, RunResult | None]:
        """Ask, check, and repair: the errors go back to the model; if its repairs fail and the task knows
        safer answers (copy-and-adapt: the example's own defaults), those are tried, without the model."""
        cand = Candidate(index=index, example=task.example)
        messages = list(task.messages)
        if self.notes:
            messages[0] = Message(role="system", content=messages[0].content + self.notes)
        result = value = None
        for attempt in range(self.max_repairs + 1):
            try:
                value, stage = ask(self.llm, task.agent, messages, task.parse, grammar=task.grammar,
                                   max_tokens=task.max_tokens, seed=seed * 100 + attempt,
                                   temperature=self._temperature if index == 0 and attempt == 0 else
                                   SAMPLE_TEMPERATURE)
            except StageFailed as e:
                cand.attempts.append(CodeAttempt(code=None, stage=e.record))
                if task.fallbacks is None:
                    e.candidate = cand  # the attempts so far (a rejected one and its reasons) stay in the record
                    raise
                break
            result = self._try(cand, task, value, stage, scenario, refused)
            if cand.ok:
                return cand, result
            errors = cand.attempts[-1].errors
            raws = [a.stage.attempts[-1].raw for a in cand.attempts if a.stage.attempts]
            if len(raws) >= 2 and raws[-1] in raws[:-1]:
                break  # the same answer again: asking once more would cost another call for it (the fallbacks follow)
            messages = [*messages, Message(role="assistant", content=stage.attempts[-1].raw),
                        Message(role="user", content=fill("repair", errors="\n".join(f"- {e}" for e in errors)))]
        for safer in (task.fallbacks(value) if task.fallbacks else []):
            stage = StageRecord(agent="fallback", messages=[], parsed={"value": safer})
            result = self._try(cand, task, safer, stage, scenario, refused)
            if cand.ok:
                break
        return cand, result

    def _try(self, cand: Candidate, task: CodeTask, value, stage: StageRecord, scenario: str,
             refused: set[str] | frozenset[str] = frozenset()) -> RunResult | None:
        """Turn an answer into code, check it and record the attempt on the candidate."""
        try:
            code = task.to_code(value)
        except EditError as e:  # an edit that does not fit the program: the message goes back to the model
            cand.attempts.append(CodeAttempt(code=None, stage=stage,
                                             errors=[ProgramError(code="edit", message=str(e))]))
            cand.ok = False
            return None
        errors, result = self._check(code, scenario, refused)
        cand.attempts.append(CodeAttempt(code=code, stage=stage, errors=errors))
        cand.code = code
        cand.ok = not errors
        return result

    def _check(self, code: str, scenario: str, refused: set[str] | frozenset[str] = frozenset()
               ) -> tuple[list[ProgramError], RunResult | None]:
        """Validate and dry-run; the errors (if any) are what the repair loop sends back. ``refused`` skills
        (ruled out by earlier feedback) may appear neither in the code nor in the run."""
        try:
            result = run_program(code, self.robot.name, scenario, limits=self.limits, learned=self.learned_code)
        except ProgramRejected as e:
            return e.errors, None
        errors = [result.error] if result.error else []
        if refused:
            calls = [n for n in ast.walk(result.program.tree) if isinstance(n, ast.Call)
                     and isinstance(n.func, ast.Name) and n.func.id in refused]
            errors += [ProgramError(code="refused", line=n.lineno, call=n.func.id, message=f"'{n.func.id}' was "
                                    "ruled out by the person's feedback; do not call it") for n in calls]
            inside = [c["skill"] for c in result.trace if c["skill"] in refused]
            if inside and not calls:
                errors.append(ProgramError(code="refused", call=inside[0], message=f"the run called '{inside[0]}' "
                                           "(inside a learned skill), which the person's feedback ruled out"))
        return errors, result

__all__ = ["Session", "BadInstruction", "MODES"]
