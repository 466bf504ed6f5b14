"""Agent 4, feedback propagation: (l_in, r_exp, c, f_i) -> (f_cot, f_hat, redo), where redo says whether the
procedure and the code are regenerated, or the code alone (the paper's classification)."""

from __future__ import annotations

import re
from typing import Literal

from pydantic import BaseModel

from genem.llm.base import LLM, Message
from genem.pipeline.agent import StageRecord, ask
from genem.pipeline.parsing import AnswerError
from genem.pipeline.prompts import prompt

GRAMMAR = r'''root ::= "Reasoning: " line "\nChange: " line "\nRedo: " ("procedure" | "code")
line ::= [^\n]+
'''


class FeedbackPlan(BaseModel):
    f_cot: str
    f_hat: str
    redo: Literal["procedure", "code"]


def parse_feedback(text: str) -> FeedbackPlan:
    if not text.strip():
        raise AnswerError("the answer was empty")
    fields = {}
    for label in ("Reasoning", "Change", "Redo"):
        m = re.search(rf"(?im)^\s*\**{label}\**\s*:\s*(.+)$", text)
        fields[label] = m.group(1).strip() if m else None
    if not fields["Change"]:
        raise AnswerError("the answer has no 'Change:' line")
    redo = (fields["Redo"] or "").lower()
    if "procedure" in redo:
        target = "procedure"
    elif "code" in redo:
        target = "code"
    else:
        raise AnswerError("'Redo:' must say procedure or code")
    return FeedbackPlan(f_cot=fields["Reasoning"] or "", f_hat=fields["Change"], redo=target)


def messages(instruction: str, r_exp: str, code: str, feedback: str) -> list[Message]:
    question = (f"Instruction: {instruction}\nCurrent procedure:\n{r_exp}\nCurrent program:\n```python\n{code.strip()}\n"
                f"```\nFeedback: {feedback}")
    return [Message(role="system", content=prompt("feedback")), Message(role="user", content=question)]


def run(llm: LLM, instruction: str, r_exp: str, code: str, feedback: str, *, constrained: bool = True,
        seed: int = 0) -> tuple[FeedbackPlan, StageRecord]:
    return ask(llm, "feedback", messages(instruction, r_exp, code, feedback), parse_feedback,
               grammar=GRAMMAR if constrained else None, max_tokens=160, seed=seed)
