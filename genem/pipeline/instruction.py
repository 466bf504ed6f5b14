"""Agent 1, expressive instruction following: l_in -> h = (h_cot, h_exp), how a human would express it."""

from __future__ import annotations

from genem.llm.base import LLM, Message
from genem.pipeline.agent import StageRecord, ask
from genem.pipeline.examples import Example
from genem.pipeline.grammars import instruction_grammar
from genem.pipeline.parsing import HumanExpression, parse_human
from genem.pipeline.prompts import prompt


def messages(instruction: str, examples: list[Example], notes: str = "") -> list[Message]:
    convo = [Message(role="system", content=prompt("instruction") + notes)]
    for e in reversed(examples):  # the most relevant example last, closest to the question
        convo.append(Message(role="user", content=f"Instruction: {e.instruction}"))
        convo.append(Message(role="assistant", content=f"Reasoning: {e.h_cot}\nHuman expression: {e.h_exp}"))
    convo.append(Message(role="user", content=f"Instruction: {instruction}"))
    return convo


def run(llm: LLM, instruction: str, examples: list[Example], *, constrained: bool = True, notes: str = "",
        seed: int = 0, temperature: float = 0.0) -> tuple[HumanExpression, StageRecord]:
    return ask(llm, "instruction", messages(instruction, examples, notes), parse_human,
               grammar=instruction_grammar() if constrained else None, max_tokens=120, seed=seed, temperature=temperature)
