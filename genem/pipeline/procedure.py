"""Agent 2, human to robot expressive motion: (l_in, h, robot capabilities) -> r = (r_cot, r_exp)."""

from __future__ import annotations

from genem.llm.base import LLM, Message
from genem.pipeline.agent import StageRecord, ask
from genem.pipeline.examples import Example
from genem.pipeline.grammars import procedure_grammar
from genem.pipeline.parsing import HumanExpression, RobotProcedure, parse_procedure
from genem.pipeline.prompts import fill
from genem.robots.description import RobotDescription


def _question(instruction: str, h_exp: str) -> str:
    return f"Instruction: {instruction}\nHuman expression: {h_exp}"


def messages(instruction: str, human: HumanExpression, robot: RobotDescription, examples: list[Example],
             capabilities: str | None = None, revise: tuple[str, str] | None = None,
             notes: str = "") -> list[Message]:
    system = fill("procedure", capabilities=capabilities or robot.capability_text()) + notes
    convo = [Message(role="system", content=system)]
    for e in reversed(examples):
        r = e.robots[robot.name]
        convo.append(Message(role="user", content=_question(e.instruction, e.h_exp)))
        convo.append(Message(role="assistant", content=f"Reasoning: {r.r_cot}\nProcedure:\n{r.r_exp}"))
    question = _question(instruction, human.h_exp)
    if revise is not None:  # a feedback round: (the current procedure, the change to make)
        question += f"\nCurrent procedure:\n{revise[0]}\nChange to make: {revise[1]}"
    convo.append(Message(role="user", content=question))
    return convo


def run(llm: LLM, instruction: str, human: HumanExpression, robot: RobotDescription, examples: list[Example], *,
        skill_names: list[str] | None = None, capabilities: str | None = None, constrained: bool = True,
        revise: tuple[str, str] | None = None, notes: str = "",
        seed: int = 0, temperature: float = 0.0) -> tuple[RobotProcedure, StageRecord]:
    names = skill_names or robot.skill_names
    return ask(llm, "procedure", messages(instruction, human, robot, examples, capabilities, revise=revise, notes=notes),
               lambda text: parse_procedure(text, names),
               grammar=procedure_grammar(names) if constrained else None, max_tokens=180, seed=seed, temperature=temperature)
