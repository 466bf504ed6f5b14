"""The paper's end-to-end ablation: one call from instruction to code, with the same examples and no
reasoning stages (no h, no r)."""

from __future__ import annotations

from genem.pipeline import codegen
from genem.pipeline.codegen import CodeTask
from genem.pipeline.examples import Example
from genem.robots.description import RobotDescription, Skill


def task(instruction: str, robot: RobotDescription, examples: list[Example], strategy: str, *,
         learned: list[Skill] | None = None, constrained: bool = True) -> CodeTask:
    if strategy == "adapt":
        return codegen.adapt_task(instruction, None, examples[0], robot, constrained=constrained, agent="end_to_end")
    messages = codegen.write_messages(instruction, None, None, robot, examples, system="end_to_end")
    return codegen.write_task(messages, robot, learned=learned, constrained=constrained, agent="end_to_end")
