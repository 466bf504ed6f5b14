"""Ranking worked examples by relevance to an instruction.

Two rankers. Semantic (the default where the embedding model is installed): the cosine between the query's and
each example instruction's MiniLM embedding (genem.llm.embeddings, numpy only). Lexical BM25 (needs nothing beyond
numpy, instant): over an example's instruction, its human expression and, for the procedure and code stages, its
robot procedure, so a query that shares no word with the instruction can still meet its reasoning. Measured by
``genem bench retrieval`` on the 138 labelled paraphrases: semantic top-1 0.81, BM25 0.47. Short lexical
matching (motifs, learned skills, worked feedback) stays on BM25.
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
    """The examples, ranked semantically (their instructions' embeddings) or by BM25 (see the module docstring)."""

    def __init__(self, examples: Sequence[Example], robot: str | None = None, with_procedure: bool = False,
                 semantic: bool | None = None):
        """``semantic``: rank by embeddings (None: where the model is installed and GENEM_RETRIEVAL is not
        "bm25")."""
        from genem.llm import embeddings

        self.examples = [e for e in examples if robot is None or robot in e.robots]
        if semantic is None:
            semantic = embeddings.semantic_default()
        self.encoder = embeddings.default_encoder() if semantic else None
        self.vectors = self.encoder.encode([e.instruction for e in self.examples]) if self.encoder else None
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
            if self.encoder is not None:  # cosines, already on one scale
                raw = list(self.vectors @ self.encoder.encode([text])[0]) if text.strip() else [0.0] * len(scores)
                top = 1.0
            else:  # BM25 scores, normalised by the best
                raw = self.index.scores(text)
                top = max(raw) if len(raw) and max(raw) > 0 else 1.0
            scores = [s + weight * r / top for s, r in zip(scores, raw)]
        order = sorted(range(len(self.examples)), key=lambda i: (-scores[i], i))
        return [self.examples[i] for i in order if self.examples[i].name not in skip][:k]
