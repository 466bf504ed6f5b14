"""Looks held while something else happens: "nod twice while looking to your left", "keep your eyes on the floor
while you say ...", "look over your right shoulder and play a chime while you're looking there".

A look motif (glance, look_down) looks and comes back by itself, so a step beside it would happen with the gaze half
the time elsewhere. A held look is made of a robot's *hold* motifs instead: ``keep_looking_aside``,
``keep_looking_down`` and ``keep_looking_up`` turn the gaze and leave it there; each one's docstring names the skill
that undoes it ("(look_forward undoes it)"). The plan becomes: the hold(s), the step done while looking, the undo(s).
A robot without hold motifs keeps the plain reading.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from genem.pipeline.grounding import Grounding
from genem.robots.description import Skill

UNDOES = re.compile(r"\((\w+)\s+undoes\s+it\)")

_GAZE = r"(?:look(?:ing)?|gaz(?:e|ing)|star(?:e|ing)|peer(?:ing)?|glanc(?:e|ing)|fac(?:e|ing)|eyes|gaze|head|face|nose)"
# "while looking to your left", "keeping your eyes on the floor", "with your head turned right": a look kept up
# during the step it goes with
GAZE_DURING = re.compile(rf"^(?:while\s+|whilst\s+|as\s+)?(?:you(?:'re|\s+are)\s+)?(?:still\s+)?(?:"
                         rf"(?:looking|gazing|staring|peering|facing)\b|(?:keeping|holding|with)\s+(?:your\s+)?"
                         rf"(?:eyes|gaze|head|face|nose|look)\b)", re.IGNORECASE)
# "keep your eyes on the floor", "keep your head turned to the left" (a "while ..." step follows)
KEEP_GAZE = re.compile(r"^(?:and\s+|then\s+)*(?:keep|hold|leave)\s+(?:your\s+)?(?:eyes|gaze|head|face|nose|look)\b",
                       re.IGNORECASE)
# "..., while you're looking there": the step goes with the look just before it
LOOKING_THERE = re.compile(r",?\s*(?:while|whilst|as|when)?\s*you(?:'re|\s+are)?\s+(?:still\s+)?(?:look(?:ing)?|"
                           r"fac(?:e|ing)|turned)\s+(?:there|that\s+way|at\s+it|over\s+there|in\s+that\s+direction|"
                           r"(?:to\s+)?(?:the|that)\s+side)\s*$", re.IGNORECASE)
# "beep twice with your head turned right": a look kept up during the rest of the clause
WITH_GAZE = re.compile(r",?\s+(?:with|keeping|holding)\s+your\s+(?:head|eyes|gaze|face|nose)\s+(?:turned|pointed|pointing|"
                       r"fixed|looking|facing|kept|held|angled|tilted|lowered|raised|bowed|bent|hung|hanging|dropped|"
                       r"down|up)\b[^,;]*$", re.IGNORECASE)
# "look down and to your left at the same time": one look two ways
BOTH_WAYS = re.compile(r"\b(?:up|down)\b.*\b(?:and|while)\b.*\b(?:left|right)\b|\b(?:left|right)\b.*\b(?:and|while)\b.*"
                       r"\b(?:up|down)\b", re.IGNORECASE)
LOOK_VERB = re.compile(rf"^(?:and\s+|then\s+)*(?:\w+ly\s+)?(?:{_GAZE}|(?:turn|move|shift)\s+your\s+(?:gaze|eyes|head))\b",
                       re.IGNORECASE)
# "then face the front again", "look straight ahead again": what the undo has done already
AHEAD_AGAIN = re.compile(r"(?:and\s+|then\s+|finally\s+)*(?:(?:face|look|turn|point|bring\s+(?:your\s+)?(?:head|eyes|gaze)"
                        r"(?:\s+back)?)\s+(?:back\s+)?(?:to\s+)?(?:the\s+)?(?:front|forwards?|ahead|straight(?:\s+ahead)?|"
                        r"centre|center)|(?:centre|center|straighten)\s+(?:up|your\s+(?:head|gaze|body))|"
                        r"look\s+(?:straight\s+)?ahead|(?:lift|raise|bring|straighten)\s+(?:your\s+)?(?:head|nose|gaze|eyes)"
                        r"(?:\s+back)?(?:\s+up)?|level\s+(?:your\s+)?(?:head|gaze)(?:\s+out)?)(?:\s+again)?"
                        r"(?:\s+(?:after|afterwards|at\s+the\s+end))?",
                        re.IGNORECASE)
LEADING_WHILE = re.compile(r"^(?:while|whilst|as)\s+(?:you(?:'re|\s+are)\s+)?", re.IGNORECASE)
_DOWN = re.compile(r"\b(?:floor|ground|feet|paws|below|beneath|downwards?|lap|bowed|bent|hung|hanging|dropped|"
                   r"lowered)\b", re.IGNORECASE)
_UP = re.compile(r"\b(?:ceiling|sky|above|overhead|upwards?|stars|roof|raised|held\s+high|high)\b", re.IGNORECASE)


def holds_of(motifs: list[Skill]) -> dict[str, str]:
    """Each hold motif's name -> the name of the skill that undoes it (from its docstring)."""
    out = {}
    for m in motifs:
        undo = UNDOES.search(m.doc)
        if undo:
            out[m.name] = undo.group(1)
    return out


def gaze_ways(clause: str, g: Grounding) -> list[str]:
    """Where a look goes: ``left``/``right`` and ``up``/``down`` (the floor, the ceiling), in the clause's order."""
    ways = [d for d in g.directions if d in ("left", "right", "up", "down")]
    if not any(d in ("up", "down") for d in ways):
        if _DOWN.search(clause):
            ways.append("down")
        elif _UP.search(clause):
            ways.append("up")
    side = next((d for d in ways if d in ("left", "right")), None)  # one side and one height at most
    height = next((d for d in ways if d in ("up", "down")), None)
    return sorted((d for d in (side, height) if d), key=ways.index)


def held_look(clause: str, g: Grounding, by_name: dict[str, Skill], holds: dict[str, str], allowed: set[str],
              moves_base: Callable[[Skill], bool] | None = None, travelling: bool = False) -> tuple[list, list] | None:
    """(the hold steps, the undo steps) of a look held in ``clause``'s directions, or None when the robot has no
    hold motif for one of them (or is not allowed it). Every side and height stated is kept, the height first (a
    turn of the base after a look down keeps it); the undoes come in reverse order. A hold and its undo are given
    the same values (a stated angle, else the hold's default) so that the undo brings the gaze back exactly. While
    ``travelling``, a side is held without the base (which has somewhere to go): a hold that turns it is no use."""
    ways = gaze_ways(clause, g)
    if not ways:
        return None
    ordered = sorted(ways, key=lambda d: d in ("left", "right"))
    usable = [h for h in holds if h in allowed and h in by_name and holds[h] in by_name]
    held, undone = [], []
    for d in ordered:
        if d in ("left", "right"):
            # the robot's usual hold for a side first ("keep_looking_aside"), then any other with a side
            fits = sorted((h for h in usable if any(p.choices == ["left", "right"] for p in by_name[h].params)),
                          key=lambda h: (h != "keep_looking_aside", h))
            if travelling and moves_base is not None:
                fits = [h for h in fits if not moves_base(by_name[h])]
        else:
            fits = [h for h in usable if d in h.split("_")]
        if not fits:
            return None
        hold, undo = by_name[fits[0]], by_name[holds[fits[0]]]
        degrees = next((p for p in hold.params if p.unit == "deg"), None)
        stated = g.angles_deg[:1] if g.angles_deg and (d in ("left", "right") or len(ways) == 1) else []
        if stated and degrees is not None and not (degrees.min or 0) <= stated[0] <= (degrees.max or 360):
            stated = [min(max(stated[0], degrees.min or 0), degrees.max or 360)]  # (as far as it goes)
        angles = stated or ([float(degrees.default)] if degrees is not None else [])
        gd = Grounding(directions=[d], angles_deg=angles, prohibited=g.prohibited)
        held.append((LEADING_WHILE.sub("", clause.strip()), hold, gd))
        undone.insert(0, ("then look ahead again", undo, gd))
    return held, undone


__all__ = ["BOTH_WAYS", "AHEAD_AGAIN", "GAZE_DURING", "KEEP_GAZE", "LOOKING_THERE", "LOOK_VERB", "WITH_GAZE", "gaze_ways",
           "held_look", "holds_of"]
