"""Prompt texts live in prompts/*.txt; this module only reads and fills them."""

from __future__ import annotations

from functools import cache
from importlib import resources


@cache
def prompt(name: str) -> str:
    try:
        return resources.files("genem.pipeline").joinpath("prompts", f"{name}.txt").read_text(encoding="utf-8")
    except FileNotFoundError:
        raise KeyError(f"no prompt file prompts/{name}.txt") from None


def fill(name: str, **fields: str) -> str:
    return prompt(name).format(**fields)
