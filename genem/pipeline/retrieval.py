"""Ranking worked examples by relevance to an instruction (lexical BM25, no model needed).

Why BM25: it needs nothing beyond numpy, is instant on a laptop, and on the labelled paraphrase set it
is measured against the alternative by ``scripts/bench_retrieval.py``. The text of an example that is
indexed is its instruction plus the human expression (and, for the procedure and code stages, the
robot procedure), so a query that shares no word with the instruction can still meet its reasoning.
"""

from __future__ import annotations

import re
from typing import Iterable, Sequence

from rank_bm25 import BM25Okapi, BM25Plus

from genem.pipeline.examples import Example

_STOP = set("""a an the and or but of to in on at by for with from as is are was were be been being it its this that
these those you your i me my we our they them their he she his her do does did can will would
should could just so if then than there here when while what which who whom how into over under up down out off
again very too also only own same such each other some any all both few more most s t""".split())
_WORD = re.compile(r"[a-z]+(?:'t)?")
# Negation is meaning ("you can recover" vs "you cannot recover"): every form of it becomes one token.
_NEGATIONS = {"not", "no", "cannot", "can't", "never", "unable", "don't", "won't", "isn't", "without", "t"}


def _stem(word: str) -> str:
    for suffix in ("able", "ing", "ed", "es", "s", "ly"):
        if word.endswith(suffix) and len(word) - len(suffix) >= 3:
            return word[: -len(suffix)]
    return word


def tokenize(text: str, keep: frozenset[str] = frozenset()) -> list[str]:
    """Stemmed content words; every negation becomes "not"; ``keep``: stop words that count here."""
    words = _WORD.findall(text.lower().replace("\u2019", "'"))
    return ["not" if w in _NEGATIONS else _stem(w) for w in words
            if w not in _STOP or w in _NEGATIONS or w in keep]


class TextIndex:
    """BM25 over short texts: the one ranking used for examples, learned skills, worked feedback and actions."""

    def __init__(self, texts: Iterable[str], plus: bool = False, keep: frozenset[str] = frozenset()):
        """``plus``: BM25+, whose term weights never reach zero. Okapi's do for a word in half the texts or more,
        which silences a word like "sit" among motifs that all share their skill group's words."""
        self.keep = keep
        self.bm25 = (BM25Plus if plus else BM25Okapi)([tokenize(t, keep) or ["_"] for t in texts])

    def scores(self, query: str, ignore: Iterable[str] = ()) -> list[float]:
        """One score per text; ``ignore`` drops query tokens (e.g. a negation that says what to do, not which)."""
        skip = set(ignore)
        return list(self.bm25.get_scores([t for t in tokenize(query, self.keep) if t not in skip] or ["_"]))


class ExampleIndex:
    """BM25 over the examples; ``fields`` picks what text of each example is indexed."""

    def __init__(self, examples: Sequence[Example], robot: str | None = None, with_procedure: bool = False):
        self.examples = [e for e in examples if robot is None or robot in e.robots]
        texts = []
        for e in self.examples:
            text = f"{e.name.replace('_', ' ')} {e.instruction} {e.h_exp}"
            if with_procedure and robot is not None:
                text += " " + e.robots[robot].r_exp
            texts.append(text)
        self.index = TextIndex(texts)

    def rank(self, query: str | list[tuple[str, float]], k: int = 3, exclude: Iterable[str] = ()) -> list[Example]:
        """The ``k`` best examples for ``query``: a text, or weighted texts whose normalised scores are summed
        (so the instruction can count more than a model's own, possibly rambling, reasoning)."""
        skip = set(exclude)
        parts = [(query, 1.0)] if isinstance(query, str) else query
        scores = [0.0] * len(self.examples)
        for text, weight in parts:
            raw = self.index.scores(text)
            top = max(raw) if len(raw) and max(raw) > 0 else 1.0
            scores = [s + weight * r / top for s, r in zip(scores, raw)]
        order = sorted(range(len(self.examples)), key=lambda i: (-scores[i], i))
        return [self.examples[i] for i in order if self.examples[i].name not in skip][:k]
