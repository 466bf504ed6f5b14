"""The compose strategy: a program built from the instruction's own clauses, one expressive motif per clause.

Each imperative clause of the instruction ("Flash your lights yellow twice", "then turn left 90 degrees"; read by
genem.pipeline.clauses) is matched to the robot's most relevant motif among those the instruction does not rule
out: BM25+ over the motifs' names, docstring lines and parameter names, plus the MiniLM cosine between the clause
and each motif's summary line; the clause's grounding (genem.pipeline.grounding) fills that motif's parameters,
and the model chooses the rest under the typed grammar, as in copy-and-adapt. Clauses that describe the situation
("A person walks past you") are not actions; an instruction made only of them gets the response its social norm
calls for (genem/pipeline/social/reactions.toml). The program is one call per step, in order.
"""

from __future__ import annotations

import ast
import math
import re
from functools import cache

from genem.pipeline.clauses import (AGAIN, ARRIVING, CONCURRENT, CONSTRAINT, ELLIPTIC, IDLE, IMPERATIVE_VERBS,
                                    LEAVING, LEAVING_NOW, MEANS, MODIFIER, NEGATED, ORDINAL, PASSING, PAUSE, PHRASAL,
                                    REPEAT_ALL, RESPOND, SAME_TIME, SET_OFF, STAY_POSED, STOP_AT, TALKING, TURN_BACK,
                                    STILLNESS, UNTIL_NEAR, WAVES_AT_YOU, WHEN_ARRIVED, WHEN_PASSED, WHEN_THEY, WITH_EACH,
                                    BETWEEN_EACH, COMPANION_TAIL, EACH_GENERIC, EACH_TIME, FACE_THING, IN_A_ROW,
                                    IN_STEPS, MIRRORED, OPPOSITE, SINGLE_QUOTED, THING_SIDE,
                                    AFTER_BRANCH, OTHERWISE, branch_labels, clauses, _from_gerund, imperative, scene_condition,
                                    unquoted)
from genem.pipeline.grounding import (FADE_OUT, NO_VOICE, NO_VOICE_AFTER, REPORTED, TOP_SPEED, TRAVEL, Grounding, bind, corrected, for_voice, ground,
                                      speaks, turns_in_place, without_manner)
from genem.pipeline.held_looks import (AHEAD_AGAIN, BOTH_WAYS, GAZE_DURING, KEEP_GAZE, LOOK_VERB, LOOKING_THERE,
                                       WITH_GAZE, held_look, holds_of)
from genem.pipeline.retrieval import TextIndex
from genem.robots.common import COLORS, SOUNDS
from genem.robots.description import Param, RobotDescription, Skill

# words that stand for a kind of value in an instruction: the query names the kind, so motifs with such a
# parameter match ("purple" -> color, "'lunch is ready'" -> say text words)
_UNIT_WORDS = {"m": "metres distance", "deg": "degrees turn", "s": "seconds"}
# words example retrieval skips but a motif's name turns on ("look up", "sit down", "lights off")
MOTION_WORDS = frozenset({"up", "down", "off", "out", "over", "under", "again"})
CAPABILITY_WEIGHT = 0.5  # (0.25, 0.5 and 1.0 measured alike on the generalize dev half)
NAME_BONUS = 3.0
MIN_SCORE = 0.5  # BM25 score below which a clause names no motif
SEM_WEIGHT = 10.0  # BM25 points per unit of cosine above SEM_FLOOR between the clause and a motif's summary
SEM_FLOOR = 0.25  # cosines below this say nothing (unrelated short texts reach 0.2-0.3 with MiniLM)
# the situation has someone wave, not at someone else ("a guard across the lobby waves to check you're working")
WAVE_SEEN = re.compile(r"\b(?:waves|is\s+waving)\b(?!\s+(?:at|to|towards)\s+(?:a|an|the|his|her|their|someone|somebody|"
                       r"another|other|people)\b)(?![^.;]*\bnot\s+(?:at|to)\s+you\b)", re.IGNORECASE)
# joint attention: "look where they're pointing", "turn to see what she is pointing at"
POINTED = re.compile(r"\b(?:look|turn|glance|see)\b.*\b(?:where|what|at\s+what)\s+(?:they|he|she|the\s+\w+)(?:'re|'s|\s+(?:is|are))?\s+"
                     r"(?:pointing|gesturing|showing)\b", re.IGNORECASE)
# a purpose after the step ("so you don't wake them", "so that they know you're friendly")
PURPOSE = re.compile(r",?\s+(?:so\s+(?:that\s+)?|in\s+order\s+that\s+)(?:you|they|he|she|it|nobody|no\s+one|everyone|people|"
                     r"the\s+\w+)\s+(?:don't|do\s+not|doesn't|won't|will\s+not|can't|cannot|can|could|know|knows|see|sees|"
                     r"feel|feels|hear|hears|notice|understand|realise|realize|aren't|are\s+not|isn't|come|comes|turn|turns|stop|"
                     r"stops|remember|remembers|look|looks|wait|waits|go|goes)\b.*$", re.IGNORECASE)
# the instruction says not to answer the situation at all
NO_REACTION = re.compile(r"\b(?:don't|do\s+not|never|mustn't|shouldn't)\s+(?:\w+\s+)?(?:react|respond|reply|answer|"
                         r"acknowledge|reciprocate)\b|\bignore\s+(?:it|them|him|her|that|this|the\s+\w+)\b|"
                         r"\bdo\s+nothing\b|\bno\s+reaction\b|\bpretend\s+(?:not\s+to|you\s+(?:didn't|did\s+not))\b",
                         re.IGNORECASE)
# a step the person must hear ("with something she can hear", "out loud", "audibly")
AUDIBLE = re.compile(r"\b(?:something|anything|a\s+way|a\s+signal|a\s+sound|one)\s+(?:that\s+)?(?:she|he|they|the\s+\w+)\s+"
                     r"(?:can|could|will|would)\s+hear\b|\baudibl[ey]\b|\bout\s+loud\b|\bthey\s+can\s+hear\b", re.IGNORECASE)
WATCH_UNTIL_GONE_S = 10.0  # how long "watch them until they've gone" watches: a walk out of sight
UNTIL_GONE = re.compile(r"\b(?:until|till)\s+(?:they|he|she|the\s+\w+)(?:'ve|'s|\s+(?:have|has|are|is))?\s+(?:gone|left|"
                        r"(?:turned|rounded|gone\s+round|gone\s+around)\s+the\s+corner|"
                        r"disappeared|vanished|out\s+of\s+(?:sight|view)|walked\s+(?:off|away))\b", re.IGNORECASE)
# "let them know you're lost", "tell him you are busy right now": a state of the robot's to be shown
FEELING_TOLD = re.compile(r"\b(?:let\s+\w+\s+know|tell\s+\w+|show\s+\w+)\s+(?:that\s+)?(?:you're|you\s+are|you\s+feel|you've\s+got|"
                          r"you\s+have\s+been|you've\s+been)\s+(?:a\s+(?:bit|little)\s+|really\s+|very\s+|so\s+)?(?P<state>[a-z]+)",
                          re.IGNORECASE)
# the motifs' words for a state told without a voice ("you're lost": confused)
FEELING_WORDS = {"lost": "confused puzzled", "confused": "confused puzzled", "puzzled": "confused puzzled",
                 "unsure": "confused puzzled", "busy": "think busy working", "occupied": "think busy working",
                 "sorry": "apologise sorry", "happy": "happy", "glad": "happy", "pleased": "happy", "sad": "sad",
                 "tired": "tired sleepy", "sleepy": "tired sleepy", "fine": "nod yes", "ok": "nod yes", "okay": "nod yes",
                 "ready": "nod yes", "listening": "listen nod", "here": "nod acknowledge",
                 "impressed": "celebrate happy amazed", "amazed": "celebrate happy amazed", "excited": "celebrate happy",
                 "delighted": "celebrate happy", "thrilled": "celebrate happy", "proud": "perk up proud",
                 "surprised": "startle surprised", "shocked": "startle surprised", "scared": "startle afraid back away",
                 "afraid": "startle afraid back away", "frightened": "startle afraid back away",
                 "interested": "tilt curious", "curious": "tilt curious", "grateful": "bow thank", "thankful": "bow thank",
                 "bored": "sigh bored", "embarrassed": "shy embarrassed", "shy": "shy embarrassed",
                 "sympathetic": "comfort sympathy", "worried": "confused worried", "impatient": "impatient"}
# "sit for them until they walk off": a step kept up until the person sets off
UNTIL_LEAVES = re.compile(r"\b(?:until|till)\s+(?:they|he|she|the\s+\w+)\s+(?:walk|walks|go|goes|leave|leaves|head|heads|move|"
                          r"moves|set|sets)(?:\s+(?:off|away|on|out))?\b", re.IGNORECASE)
# a condition on someone coming near: "only wake up if someone comes near you", "if anyone gets within a metre of you"
NEAR_DEFAULT_M = 2.0  # "near", "close": someone who stops to talk (1.5-2 m away; proxemics' social zone starts at 1.2 m)
NEAR_WAIT_S = 15.0  # how long the robot waits for someone to come near, when no time is said
IF_NEAR = re.compile(r",?\s*(?:but\s+)?(?:only\s+)?(?:if|when|whenever|once|as\s+soon\s+as|in\s+case)\s+(?:someone|somebody|anyone|"
                     r"anybody|a\s+person|people|a\s+visitor|a\s+guest|they|he|she)\s+(?:\w+\s+)?(?:comes?|gets?|walks?|"
                     r"steps?|moves?|wanders?|is|are|approach(?:es)?)\s+(?:up\s+)?(?:(?:really\s+|very\s+)?(?:near|close|closer|"
                     r"nearby)|within\s+(?P<n>\d+(?:\.\d+)?|an?|one|two|three|half\s+a)\s+(?P<unit>metres?|meters?|m|cm|centimetres?|steps?))?"
                     r"(?:\s+(?:(?:to|by|of)\s+)?you)?(?:\s+first)?\b", re.IGNORECASE)
# "otherwise stay asleep", "or else just keep still": the alternative is to stay as it is (nothing to do)
OTHERWISE_AS_IS = re.compile(r"(?:or\s+)?(?:otherwise|else|if\s+not|if\s+nobody\s+(?:does|comes))\s*,?\s*(?:just\s+)?"
                             r"(?:stay|keep|remain|carry\s+on|do\s+nothing|don't\s+(?:do|move|react)|sleep|rest|wait)\b",
                             re.IGNORECASE)
# "if they wander off, don't chase them": a step that goes to someone goes to where they are, and no further
NO_CHASE = re.compile(r"\b(?:don't|do\s+not|never|without|no|not)\s+(?:\w+\s+)?(?:chas(?:e|ing)|follow(?:ing)?|go(?:ing)?\s+after|"
                      r"run(?:ning)?\s+after|pursu(?:e|ing)|trail(?:ing)?)\b", re.IGNORECASE)
CHASING = ("approach_person", "follow_person")  # the motifs that keep after a person who moves
# "pause 1s", "then wait 2 secs": a wait and nothing else is stillness, not a patient fidget or a beep's gap
BARE_WAIT = re.compile(r"(?:(?:and|then)\s+)*(?:wait|pause|rest|freeze|hold\s+still|hold\s+on|stop)(?:\s+(?:for|about|around|"
                       r"roughly|another|just|then|a|an|\d+(?:\.\d+)?|one|two|three|four|five|half|and|quarter|ten|"
                       r"secs?|seconds?|s|ms|milliseconds?|moments?|beat|bit))*\s*[.!]?")
KIND_BONUS = 2.0  # per kind of stated value (colour, count, distance...) the motif has (or lacks) a parameter for


def query(clause: str, g: Grounding | None = None) -> str:
    """The clause as a motif query: quoted words become 'say text', colours 'color', numbers with units the
    kind of value (``g``: the clause's grounding, if already read)."""
    from genem.robots.common import COLORS

    q = re.sub(r'"[^"]*"|\u201c[^\u201d]*\u201d|' + SINGLE_QUOTED, " say text words ", clause)
    g = g or ground(clause)
    extra = []
    if g.speech and q == clause:  # words to say, reported rather than quoted ("wish them a happy birthday")
        extra.append("say text")
        q = _without_reported(clause)  # "tell them to leave the package": the words are not what the robot does
    if g.colours:
        extra.append("color light")
    if g.counts:
        extra.append("times")
    for kind, values in (("m", g.distances_m), ("deg", g.angles_deg), ("s", g.durations_s)):
        if values:
            extra.append(_UNIT_WORDS[kind])
    q = re.sub(rf"\b({'|'.join(COLORS)})\b", " ", q, flags=re.IGNORECASE)
    q = CONSTRAINT_WORDS.sub(" ", q)  # "wake up without a sound": the grounding keeps the rule; the step is waking
    # "spin round with your light red": the light is how the step is done (lit alongside), not the step
    q = re.sub(r"(?<=\w)\s+with\s+(?:your|the|its)\s+(?:lights?|leds?|light\s+strip)\b(?:\s+(?:on|lit|glowing|shining|pulsing|"
               r"flashing|blinking))?", " ", q, flags=re.IGNORECASE)
    # "give them a small nod": a light verb, the noun after it says the step
    q = re.sub(r"\b(?:give|gives|giving|do|does|make|makes)\s+(?:them|him|her|everyone|the\s+\w+)?\s*(?=(?:a|an|one|two|three|"
               r"four|five|another|some|\d+)\s)", " ", q, flags=re.IGNORECASE)
    for phrasal, meaning in PHRASAL:  # "light up" is not "look up"
        q = re.sub(phrasal, meaning, q, flags=re.IGNORECASE)
    return f"{q} {' '.join(extra)}"


class Composer:
    """Matches clauses to a robot's motifs."""

    def __init__(self, robot: RobotDescription, motifs: list[Skill], uses: dict[str, set[str]] | None = None,
                 semantic: bool | None = None):
        """``uses``: the robot skills each motif calls (their groups' everyday words are indexed with it).
        ``semantic``: also rank by the MiniLM cosine between a clause and each motif's name and summary line, which
        knows that "act surprised" is a startle (None: as for example retrieval, see genem.pipeline.retrieval)."""
        self.robot = robot
        self.uses = uses or {}
        own = [s for s in robot.skills if s.group != "perception"
               and not any(p.type == "person" and p.required for p in s.params)]
        everything = [*motifs, *own]
        self.by_name: dict[str, Skill] = {}
        for m in everything:  # a learned or built-in motif before a robot skill of the same name
            self.by_name.setdefault(m.name, m)
        # looks that stay put while other steps run, and what undoes each (genem.pipeline.held_looks): used only
        # for a look held during a step, never picked by their words, so not ranked (nor the undo of a hold that
        # exists only for it, turning back by as much)
        self.holds = holds_of(everything)
        self.undo_only = {u for u in self.holds.values() if u in self.by_name and any(
            h in self.by_name[u].doc for h in self.holds)}
        # (and a motif only a rule of this module places: "keep_eyes_off" reads like "keep your eyes on them")
        self.motifs = [m for m in everything if m.name not in self.holds and m.name not in self.undo_only
                       and m.name not in RULE_ONLY]
        self.all_motifs = everything  # (what a plan may use: the ranked ones and the holds)
        self.group_of = group_of = {s.name: s.group for s in robot.skills}
        words = robot.group_words or {}

        def text(m: Skill) -> str:
            params = " ".join(p.name.replace("_", " ") for p in m.params)
            name = m.name.replace("_", " ")
            return f"{name} {name} {m.doc} {params}"

        def capability_words(m: Skill) -> str:
            called = (uses or {}).get(m.name, set()) if m.group == "motif" else {m.name}
            groups = {group_of.get(c) for c in called}
            return " ".join(words.get(g, "") for g in groups if g) or "_"

        # what a motif is (its name, docstring, parameters) weighs more than the everyday words of the capabilities
        # it uses, which many motifs share ("nod" is a head word: it would otherwise rank every head motif)
        self.index = TextIndex((text(m) for m in self.motifs), plus=True, keep=MOTION_WORDS) if self.motifs else None
        self.capability_index = TextIndex((capability_words(m) for m in self.motifs), plus=True,
                                          keep=MOTION_WORDS) if self.motifs else None
        # "say goodbye and leave": an "and" followed by the first word of a motif's name starts a new clause
        from genem.llm import embeddings

        self.encoder, self.vectors = None, None
        if semantic is None:
            semantic = embeddings.semantic_default()
        if semantic and self.motifs:
            self.encoder = embeddings.default_encoder()
            self.vectors = self.encoder.encode([summary(m) for m in self.motifs])
        from genem.pipeline.grounding import ACTIONS

        verbs = sorted({m.name.split("_")[0] for m in self.motifs if len(m.name.split("_")[0]) > 2}
                       | {w for w in ACTIONS if not w.endswith(("s", "ing"))} | IMPERATIVE_VERBS)
        self._verbs = frozenset(verbs)
        # "two beeps and one long blink": so does an "and" before a counted action
        counted = "|".join(sorted({w for w in ACTIONS if len(w) > 2} | {"glow", "light"}))  # ("a beep and a red glow")
        self._and_verb = re.compile(rf"(?<!\bforward)(?<!\bforwards)\s+and\s+(?=(?:{'|'.join(verbs)})\b|(?:one|two|three|four|five|a|an|\d+)\s+"
                                    rf"(?:\w+\s+)?(?:{counted})\b)", re.IGNORECASE) if verbs else None

    def pick(self, clause: str, allowed: set[str], g: Grounding | None = None) -> Skill | None:
        if self.index is None:
            return None
        g = g or ground(clause, self.robot)
        q = query(clause, g)
        voiceless = not any(s.group == "speech" for s in self.robot.skills) or not any(
            _speaks(self.by_name[a]) or self.group_of.get(a) == "speech" for a in allowed if a in self.by_name)
        if g.speech and voiceless and re.match(
                r"(?:\w+ly\s+)?(?:ask|request|tell|call|let\s+\w+\s+know|inform)\b", clause.strip().lower()):
            state = FEELING_TOLD.search(clause)
            # "let them know you're lost": without a voice, the state shown ("lost", "busy"); else catch their eye
            q = FEELING_WORDS.get(state.group("state").lower(), state.group("state")) if state else q + " get attention"
        shown = re.match(r"(?:\w+ly\s+)?show\b", clause.strip().lower()) and FEELING_TOLD.search(clause)
        if shown and shown.group("state").lower() in FEELING_WORDS and not g.speech:
            q = FEELING_WORDS[shown.group("state").lower()]  # "show him you're impressed": the state, shown
        if re.match(r"(?:\w+ly\s+)?(?:show|let)\s+\w+\s+(?:know\s+)?(?:that\s+)?you\s+(?:understand|agree|get\s+it|"
                    r"got\s+it|heard|hear\s+(?:them|him|her)|see|know|follow)\b", clause.strip().lower()) and not g.speech:
            q = "nod yes acknowledge"  # "show them you understand": a nod
        raw = [a + CAPABILITY_WEIGHT * b for a, b in zip(self.index.scores(q, ignore=("not",)),
                                                         self.capability_index.scores(q, ignore=("not",)))]
        # a clause that says a motif's name outright ("nod slowly", "look around") means that motif
        said = _words(clause)
        raw = [r + NAME_BONUS if _names(said, m) else r for r, m in zip(raw, self.motifs)]
        if self.encoder is not None:
            plain = re.sub(r'"[^"]*"|\u201c[^\u201d]*\u201d', "something", clause)
            if g.speech:  # "tell them to leave the package": meant is telling, not leaving
                plain = _without_reported(plain, "something")
            cos = self.vectors @ self.encoder.encode([plain])[0]
            raw = [r + SEM_WEIGHT * max(0.0, float(c) - SEM_FLOOR) for r, c in zip(raw, cos)]
        kinds = _stated_kinds(g)
        # a stated value needs a home: a motif with a parameter for each kind of value the clause states ranks up
        scores = [r + KIND_BONUS * (len(kinds & _param_kinds(m)) - len(kinds - _param_kinds(m) - {"count"}))
                  if r > 0 else 0.0 for r, m in zip(raw, self.motifs)]
        # the motifs a stated value or a rule calls for, never picked by their words alone
        allowed = allowed - {name for name, needed in (("go_to_spot", g.spot_m), ("go_part_way", g.part_way),
                                                       ("go_to_person", False), ("sees_person", False),
                                                       ("sees_wave", False)) if not needed}
        if not re.search(r"\b(?:back|backs|backwards?|revers\w*|retreat\w*|behind)\b", clause.lower()):
            allowed = {a for a in allowed if "backward" not in a}  # "drive half a metre": forwards, unless said
        if not re.search(r"\b(?:wait|waits|waiting|until|till|await|once|for\s+(?:them|him|her|someone))\b", clause.lower()):
            allowed = {a for a in allowed if not a.startswith(("wait_", "await_"))}  # waiting is picked by its words
        if not re.search(r"\b(?:until|till|for)\s+(?:they|he|she|them|him|her|the\s+\w+|a|their|his)\s+(?:to\s+)?"
                         r"(?:ask|asks|question)", clause.lower()):
            allowed = allowed - {"wait_for_question"}  # "wait ... instead of asking them" is no wait for a question
        if not re.search(r"\b(?:away|avert\w*|aside|off\s+to|not\s+at|(?:don't|never)\s+(?:\w+\s+)?(?:look|stare))\b",
                         clause.lower()):
            allowed = allowed - {"look_away"}  # "look left" is a glance; looking away is picked by its words
        if g.speech and re.search(r"[\"'\u201c\u2018]", clause) and not re.search(r"\b(?:good\s*-?\s*bye|bye|farewell|see\s+you|so\s+long|take\s+care|leav\w*|left|going|goes|go\s+home|"
                         r"off\s+you\s+go|until\s+next|later|nice\s+day|safe\s+(?:trip|journey)|part\w*|cheerio)\b",
                         clause.lower()):
            allowed = allowed - {"say_goodbye"}  # words to say are a farewell by their words, not for being in a colour
        if re.search(r"\bstretch\w*\s+(?:\w+\s+){0,2}(?:up|upwards|tall|taller|high|higher)\b", clause.lower()):
            allowed = allowed - {"stretch"}  # "stretch up as tall as you can": not a play bow, front end down
            allowed = {a for a in allowed if re.search(r"tall|up", a)} or allowed  # but a rise, or a look up
        if re.match(r"(?:\w+ly\s+)?(?:look|looks|glance|peek|gaze|stare|peer|(?:turn|move|shift)\s+your\s+(?:gaze|eyes))\b",
                    clause.strip().lower()):
            # "look right": the gaze moves (head, or a body that looks with itself), not only the base
            gazing = {m.name for m in self.motifs if self._moves_gaze(m)}
            allowed = (allowed & gazing) or allowed
            vertical = [d for d in g.directions if d in ("up", "down")]
            if vertical and not {"left", "right"} & set(g.directions):  # "glance down at your feet": a look down
                allowed = {a for a in allowed if vertical[0] in a.split("_")} or allowed
            if len({"left", "right"} & set(g.directions)) == 1 and not re.search(r"\b(?:a)?round\b", clause.lower()):
                allowed = {a for a in allowed if "around" not in a.split("_")} or allowed  # one side, not both
        if re.search(r"\b(?:your|the|its)\s+head\b", clause.lower()) and not re.search(
                r"\b(?:base|wheels|whole\s+body|whole\s+self|drive|walk|roll|legs)\b", clause.lower()):
            # "move your head": the head moves (the body, on a robot that looks with it), the base stays
            heads = {m.name for m in self.motifs if self._moves_gaze(m) and not self._uses_group(m, "base")}
            moving = {m.name for m in self.motifs if m.group == "motif"} if re.search(r"\bmove\b", clause.lower()) else heads
            allowed = (allowed & heads & moving) or (allowed & heads) or allowed  # ("move": a motif that moves it)
        if re.match(r"(?:\w+ly\s+)?(?:dim|brighten|switch|turn|make|set|change|put)\s+(?:on\s+|off\s+|up\s+|down\s+)?"
                    r"(?:your|the|its|my)?\s*(?:lights?|leds?|lamp|light\s+strip)\b", clause.strip().lower()):
            # "dim your light": the light is what the step changes
            lit = {m.name for m in self.motifs if self._light_only(m)}
            allowed = (allowed & lit) or allowed
        if g.colours and g.light_pattern in ("", "solid") and not g.counts and not re.search(
                r"\b(?:blink|flash|pulse|puls|strob|twinkl|flicker)", clause.lower()):
            # "red light, 4 seconds": a steady light unless the clause says it flashes
            allowed = {a for a in allowed if not re.search(r"blink|pulse|flash", a)} or allowed
        if AUDIBLE.search(clause):  # "with something she can hear": a step that makes a sound or says something
            allowed = {a for a in allowed if self._uses_group(self._motif(a), "sound")
                       or self._uses_group(self._motif(a), "speech")} or allowed
        if any(a == "blink" for a, _ in g.counts) and not g.sounds:  # "two short flashes": of the light
            allowed = {a for a in allowed if self._light_only(self._motif(a))} or allowed
        if len(set(g.sounds)) == 1 and g.sounds[0] in allowed and not g.speech and re.match(
                r"(?:and\s+|then\s+)*play\b", clause.strip().lower()):
            allowed = {g.sounds[0]}  # "play two chimes": the chime motif (its repeats spaced), not two sounds at once
        if g.durations_s and BARE_WAIT.fullmatch(clause.strip().lower()) and "hold_still" in allowed:
            allowed = {"hold_still"}
        speaking = [i for i, m in enumerate(self.motifs) if m.name in allowed and any(p.name == "text" for p in m.params)]
        if g.speech and speaking:  # words to say need a step that says them
            allowed = {self.motifs[i].name for i in speaking}
        order = sorted((i for i, m in enumerate(self.motifs) if m.name in allowed), key=lambda i: (-scores[i], i))
        if not order or scores[order[0]] < MIN_SCORE:
            return None
        return self.motifs[order[0]]

    def plan(self, instruction: str, allowed: set[str]) -> list[tuple[str, Skill, Grounding]]:
        """(clause, motif, the clause's grounding) for every imperative clause that names a motif. A clause that
        happens during the step before it and states a colour ("while glowing green", "keeping your light yellow
        the whole time") lights the light, without waiting, just before that step."""
        instruction = corrected(instruction)  # "nod twice, no, make that three times": as corrected
        # "(if you use your light at all, keep it dim)": a rule for a light it may not show, no step of its own
        instruction = IF_AT_ALL.sub(" ", instruction).strip()
        if NO_VOICE.search(instruction) or NO_VOICE_AFTER.search(instruction):
            # "(if you can't talk, a beep will do)": the telling, or what does instead
            voice = speaks(self.robot, instruction) and any(_speaks(self.by_name[a]) for a in allowed if a in self.by_name)
            instruction = for_voice(instruction, voice)
        steps: list[tuple[str, Skill, Grounding]] = []
        verb = ""
        light = self._light_skill(allowed)
        whole = ground(instruction, self.robot)
        said = whole.speech
        alongside = False
        split = [(part, acting) for clause, acting in clauses(instruction) for part in _companion_split(clause)]
        # ("alternate a yellow flash and a beep": one step that takes turns, not two)
        parts = [(part, acting) for clause, acting in split
                 for part in (self._and_verb.split(clause) if self._and_verb and not ALTERNATE.match(clause.strip())
                              else [clause])]
        # "if nobody is in front of you, roll forward; if somebody is, beep": the branch each part's steps run in
        probes = {"ahead": "sees_person", "there": "sees_person", "waves": "sees_wave"}
        labels = [b if probes.get(b.lstrip("!")) in allowed else "" for (clause, _), b in zip(split, branch_labels(split))
                  for _ in (self._and_verb.split(clause) if self._and_verb and not ALTERNATE.match(clause.strip())
                            else [clause])]
        marked, branch, branch_start = 0, "", 0  # the steps from ``marked`` on were made by a part in ``branch``
        made_from = 0
        # an instruction that names nobody ("go another 50 cm") is not done to a person: no motif for one
        pickable = allowed if PERSON.search(unquoted(instruction)) else {a for a in allowed if not self._for_someone(a)}
        skip: set[int] = set()  # later parts a step has already read
        negated_before = False  # the clause before was a prohibition
        only_if_near = 0.0  # the steps from here on run only if someone comes this near (m)
        first_guarded = None  # the index of the first step they wait for
        release: tuple[int, list] | None = None  # a held look's undo, due once the steps have grown past the index
        # "All at the same moment: sound the alert, flash red and back up": the steps listed start together
        together = ALL_AT_ONCE.search(unquoted(instruction))
        together_text = together.group("rest").lower() if together else ""
        together_first = True
        released_at = -1  # len(steps) just after a held look was undone
        for k, (clause, acting) in enumerate(parts):
            if release is not None and len(steps) > release[0]:
                steps += release[1]
                release, released_at = None, len(steps)
            if branch:
                steps[marked:] = [(c, m, gs.model_copy(update={"when": branch})) for c, m, gs in steps[marked:]]
            if labels[k] != branch:
                branch_start = len(steps)  # the first step of this branch is made from here
            if len(steps) > marked:
                made_from = marked  # where the last part that made steps began
            marked, branch = len(steps), labels[k]
            if k in skip:
                continue
            if branch and scene_condition(clause, branch.lstrip("!")) is not None:
                continue  # "if somebody is in your way": the condition of the steps after it, no step
            if branch and OTHERWISE.match(clause.strip()):
                clause = OTHERWISE.sub("", clause.strip()) or clause  # "otherwise keep perfectly still"
            if not branch and any(labels[:k]) and AFTER_BRANCH.match(clause.strip()):
                clause = AFTER_BRANCH.sub("", clause.strip())  # "either way, beep": after the branches
                if not clause:
                    continue
            on_words = WHEN_THEY.match(clause.strip())
            waiter = ("wait_for_question" if on_words and on_words.group("ask") else "let_them_finish") if on_words else ""
            leaving = LEAVING.match(clause.strip().lower())
            if leaving and leaving.end() >= len(clause.strip().rstrip(" ,.")) - 1:
                waiter = "wait_until_leaving"  # "After they leave, turn off your lights": once they have set off
            if not waiter and WHEN_PASSED.match(clause.strip()):
                waiter = "let_them_pass"  # "once they've gone past, play a chime"
            elif not waiter and WHEN_ARRIVED.match(clause.strip()) and not steps:
                waiter = "await_person"  # "when the person walking up to you stops, nod": once they are there
            near = IF_NEAR.search(clause)
            if near and (near.group("n") or re.search(r"near|close|nearby", near.group(0), re.IGNORECASE)):
                # "only wake up if someone comes near you": the steps from here on wait for someone to come near
                stated = ground(near.group(0), self.robot).clearance_m if near.group("n") else []  # "within a metre"
                only_if_near = stated[0] if stated else NEAR_DEFAULT_M
                first_guarded = len(steps) if first_guarded is None else first_guarded
                clause = (clause[:near.start()] + " " + clause[near.end():]).strip(" ,")
                clause = re.sub(r"^(?:only|just)\s+", "", clause, flags=re.IGNORECASE)
                if not re.search(r"[a-z]", clause, re.IGNORECASE):
                    continue
            if OTHERWISE_AS_IS.match(clause.strip()) and only_if_near:
                continue  # "otherwise stay asleep": nothing to do
            if waiter == "wait_until_leaving" and "wait_until_leaving" in allowed and made_from < len(steps) and \
                    re.match(r"(?:just\s+)?as\s+", clause.strip(), re.IGNORECASE):
                # "three slow nods as she goes": the steps before it are done once they set off
                steps.insert(made_from, (clause, self._motif(waiter), Grounding()))
                continue
            if waiter and waiter in allowed and (acting or k + 1 < len(parts)):
                # "only when they ask whether you got it, nod": wait for their question, then the step ("stay still
                # until they've finished": waiting without moving)
                still = k > 0 and bool(STILLNESS.search(parts[k - 1][0]))
                steps.append((clause, self._motif(waiter), Grounding(still=still)))
                negated_before = False  # "don't interrupt her; once she has finished, confirm ...": a new order
                continue
            if not acting:
                continue
            clause = ORDINAL.sub("", clause.strip()).strip()  # "second, make it yellow": the order is the plan's
            clause = IN_A_ROW.sub("", clause).strip(" ,")  # "three turns, one after another": how they follow
            if not clause:
                continue
            # "stay put so you don't wake them": the purpose is no step of its own
            clause = PURPOSE.sub("", clause).strip() or clause
            if not clause:
                continue
            low = clause.lower()
            if released_at == len(steps) and (AHEAD_AGAIN.fullmatch(low.strip(" ,.")) or FACE_FRONT.fullmatch(
                    low.strip(" ,."))):
                continue  # "nod twice while looking left, then face the front again": the held look is undone
            looked = self._held_look_step(instruction, clause, low, k, parts, steps, allowed)
            if looked is not None:
                clause, low, release, done = looked
                if done:
                    released_at = len(steps) if release is None else released_at
                    continue
            if steps and TAKES_ONLY.fullmatch(low.strip(" ,.")) and not steps[-1][2].durations_s:
                taken = ground(clause, self.robot)
                if taken.durations_s:  # "turn a full circle, slowly enough that it takes about ten seconds"
                    c, m, gs = steps[-1]
                    steps[-1] = (f"{c}, {clause}", m, gs.model_copy(update={
                        "durations_s": taken.durations_s[:1], "pace": gs.pace or taken.pace}))
                    continue
            if steps and STOP_ONLY.fullmatch(low.strip(" ,.")) and self._uses_group(steps[-1][1], "base") and \
                    "hold_still" in allowed:  # "rotate right for three seconds, then stop and chime": a moment's stop
                steps.append((clause, self._motif("hold_still"), Grounding(durations_s=[STOP_S])))
                continue
            capped = ground(clause, self.robot).speeds_mps if steps and SPEED_CAP.match(low) else []
            if capped:
                c, m, gs = steps[-1]  # "roll forward one metre, no faster than 20 centimetres a second"
                steps[-1] = (f"{c}, {clause}", m, gs.model_copy(update={"speeds_mps": capped}))
                continue
            if NEGATED.match(low) or NO_REACTION.match(low):  # "don't follow them when they go", "ignore it": a
                negated_before = True  # prohibition (grounded), not a step
                continue
            if re.fullmatch(r"(?:and\s+)?turn(?:\s+(?:a)?round)?", low) and k + 1 < len(parts) and POINTED.search(parts[k + 1][0]):
                continue  # "turn and look where they're pointing": one step, below
            pointed = POINTED.search(low)
            if pointed and "turn" in pickable:
                # "look where they're pointing" (the situation says where: "behind you, over your right shoulder")
                situation = " ".join(c for c, a in parts if not a)
                there = ground(situation, self.robot)
                sides = [d for d in there.directions if d in ("left", "right")]
                if sides:
                    deg = 135.0 if re.search(r"\bbehind\s+(?:you|the\s+robot)\b", situation, re.IGNORECASE) else (
                        there.angles_deg[0] if there.angles_deg else 90.0)
                    steps.append((clause, self._motif("turn"), Grounding(directions=sides[:1], angles_deg=[deg])))
                    continue
            if STILLNESS.search(low) and k + 1 < len(parts) and WHEN_THEY.match(parts[k + 1][0].strip()) and re.match(
                    r"(?:stay|keep|remain|be|don't|do\s+not|never)\b", low):
                continue  # "stay silent and don't move a thing until they've hung up": how the wait after it is done
            again = REPEAT_ALL.match(low)
            if again and steps:  # "go forward a metre, turn left 120 degrees, and do that three times in all"
                n = _times(again.group("n"), more=bool(re.search(r"\b(?:more|again|over)\b", low)))
                if n and n > 1:
                    steps[:] = steps * min(n, 10)
                continue
            if SET_OFF.fullmatch(low) and k + 1 < len(parts):  # the clause after it says where to
                continue
            if STOP_AT.fullmatch(low) and steps and steps[-1][1].name in ("approach_person", "follow_person"):
                # "go over and stop in front of them", "stop about a metre short": where the approach ends
                at = ground(clause, self.robot).distances_m
                if at:
                    c, m, gs = steps[-1]
                    steps[-1] = (c, m, gs.model_copy(update={"distances_m": at}))
                continue
            brighter = BRIGHTER.fullmatch(low)
            lit = next((j for j in range(len(steps) - 1, -1, -1) if self._light_only(steps[j][1])), None)
            if brighter and lit is not None:
                # "then make it brighter for another two": the light again, brighter (dimmer), as long as said
                c, m, gs = steps[lit]
                level = (gs.brightness or [0.5])[0]
                level = min(1.0, max(level * 2, level + 0.3)) if brighter.group("way") == "brighter" else max(0.1, level / 2)
                held = ground(clause, self.robot).durations_s
                more = re.search(r"\b(?:another|a\s+further|for)\s+(\d+(?:\.\d+)?|one|two|three|four|five|six|ten)\s*$", low)
                if not held and more and gs.durations_s:  # "for another two": of the unit before (seconds)
                    held = [float(_times(more.group(1)) or more.group(1))]
                steps.append((clause, m, gs.model_copy(update={"brightness": [round(level, 2)],
                                                                "durations_s": held or gs.durations_s})))
                continue
            if LIGHT_OUT.fullmatch(low) and "lights_off_now" in allowed:
                steps.append((clause, self._motif("lights_off_now"), Grounding()))  # "let the light go out with the last nod"
                continue
            dark = GO_DARK.fullmatch(low)
            if dark and "lights_off_now" in allowed and "hold_still" in allowed:
                # "go dark for a second": the light off, and a pause that long before what comes next
                held = ground(clause, self.robot).durations_s
                steps.append((clause, self._motif("lights_off_now"), Grounding()))
                if held:
                    steps.append((clause, self._motif("hold_still"), Grounding(durations_s=held)))
                continue
            if re.fullmatch(r"(?:(?:then|and)\s+)*(?:(?:the|your)\s+)?(?:lights?\s+)?off",
                            low) and "lights_off_now" in allowed and any(self._uses_light(m) for _, m, _ in steps):
                steps.append((clause, self._motif("lights_off_now"), Grounding()))  # "red light, 4 seconds, then off"
                continue
            if k + 1 < len(parts) and re.fullmatch(r"(?:hey|hi|hello|ok|okay|so|um|well|oh|right|morning)(?:\s+there)?", low) \
                    and not (low == "right" and verb):  # ("look left, then right; beep": a side, its verb elided)
                continue  # "Hey, could you ...": an interjection before the order, no greeting
            if negated_before and not self._own_action(low) and not imperative_verb(low):
                continue  # "don't ask them to move — no sounds, words or lights": the rest of the prohibition
            negated_before = False
            # "sit down and stay sitting for 10 s": the pose held; "just stay as you are": still, doing nothing
            if ((STAY_POSED.match(low) and steps) or IDLE.fullmatch(low)) and "hold_still" in allowed:
                steps.append((clause, self._motif("hold_still"), ground(clause, self.robot)))
                continue
            each, between = WITH_EACH.search(low), BETWEEN_EACH.search(low)
            each = each if each and steps and (each.group("what") in steps[-1][1].name
                                                 or each.group("what") in EACH_GENERIC) else EACH_TIME.search(low)
            if between and not (steps and (between.groupdict().get("what") is None
                                           or between.group("what") in steps[-1][1].name
                                           or between.group("what") in EACH_GENERIC)):
                between = None
            if (each or between) and steps:
                # "nod four times, and flash green once with every nod": one flash with each nod; "with a beep in
                # between each turn": a beep between the turns, not after the last
                companion = (each.re if each else BETWEEN_EACH).sub("", clause)
                run = len(steps) - 1  # '"three", "two", "one", with a beep after each number': a run of the same step
                # (looks one way and another are a run too: "look right, then left, beeping each time you reach a side")
                at_side = bool(each and re.search(r"\b(?:reach|get\s+to|arrive\s+at|come\s+to)\b", each.group(0)))
                while run > 0 and (steps[run - 1][1].name == steps[-1][1].name or (
                        at_side and self._is_look(steps[run - 1]) and self._is_look(steps[-1]))) and not steps[-1][2].counts:
                    run -= 1
                if len(steps) - run > 1:
                    bare = companion
                    this_g = ground(bare, self.robot)
                    this = self.pick(bare, pickable, this_g)
                    if this is not None:
                        ran = steps[run:]
                        del steps[run:]
                        for r, st in enumerate(ran):
                            held = held_look(st[0], st[2], self.by_name, self.holds, allowed) if at_side and \
                                self._is_look(st) else None
                            steps += held[0] if held else [st]  # (at the side: the look held while it happens)
                            if each or r < len(ran) - 1:
                                steps.append((clause, this, this_g.model_copy(update={"counts": [("", 1)]})))
                            steps += held[1] if held else []
                        continue
                prev_clause, prev, prev_g = steps.pop()
                what = (each or between).groupdict().get("what") or ""
                n = (prev_g.count_for(what) if what else None) or (prev_g.counts[0][1] if prev_g.counts else 2)
                bare = re.sub(r"^\s*(?:do|and|then)\b[\s,]*|[\s,]+$", "", companion, flags=re.IGNORECASE)
                if not re.search(r"[a-z]", bare, re.IGNORECASE) and k + 1 < len(parts) and parts[k + 1][1]:
                    # "and after each nod, blink your light white once": what goes after each is the next part
                    skip.add(k + 1)
                    clause = bare = parts[k + 1][0]
                bare = bare or clause
                this_g = ground(bare, self.robot)
                this = self.pick(bare, pickable, this_g)
                one = [("", 1)]
                dark = "lights_off_now" if "lights_off_now" in allowed else None
                alongside_each = each is not None and each.re is WITH_EACH and not re.match(
                    r"(?:after|following|at\s+the\s+end\s+of|by\s+the\s+end\s+of)\b", each.group(0),
                    re.IGNORECASE)  # "with every nod"; not "after each"
                items = _spoken_items(prev, prev_g) if what in ("number", "word", "count", "name") else []
                if items:  # "count from one to five, with a blue flash for every number": one number at a time
                    n = len(items)
                for r in range(min(n, 10)):
                    steps.append((prev_clause, prev, prev_g.model_copy(
                        update={"counts": one, **({"speech": [items[r]]} if items else {})})))
                    if not each and r == min(n, 10) - 1:
                        break  # between the repeats: none after the last
                    if this_g.colours and light is not None and dark and alongside_each:  # the light on during each one
                        self._alongside(steps, clause, this_g.model_copy(update={"counts": [], "light_pattern": "solid"}),
                                        allowed)
                        steps.append((clause, self._motif(dark), Grounding()))
                        if "hold_still" in allowed:  # off long enough to be seen as off
                            steps.append(("dark between", self._motif("hold_still"), Grounding(durations_s=[0.3])))
                    elif this is not None:
                        steps.append((clause, this, this_g.model_copy(update={"counts": one})))
                continue
            means = MEANS.match(low)
            if means and re.fullmatch(r"(?:only\s+|just\s+)?(?:your|its|the)\s+(?:body|gestures?|movements?|head)(?:\s+(?:only|alone))?",
                                      means.group("means").strip()):
                means = None  # "reply using only your body": how (no words), not what; the answer comes after
            if means:  # "let them know with a quick nod that you saw them": the nod is the step
                clause = means.group("means") + (means.group("during") or "")  # ("... with your light while she talks")
                if re.fullmatch(r"(?:your|the|its)\s+lights?", means.group("means").strip(), re.IGNORECASE):
                    clause = f"keep {means.group('means').strip()} on{means.group('during') or ''}"  # lit, not switched
                gerund = re.match(r"([a-z]+ing)\b", clause)
                clause = _from_gerund(gerund.group(1)) + clause[gerund.end():] if gerund else clause
                low = clause.lower()
            by_doing = BY_DOING.search(clause) if not means else None
            if by_doing and self._own_action(_from_gerund(by_doing.group("ger").lower())):
                # "get out of their way by moving about a metre to your left": the doing is the step
                clause = _from_gerund(by_doing.group("ger").lower()) + by_doing.group("rest")
                low = clause.lower()
            again = AGAIN.match(low)
            if again and steps and not REPEAT_ALL.match(low):  # "turn right and beep, then do it again"
                extra = _times(again.group("n")) if again.group("n") else 1
                steps[:] = steps * min(1 + (extra or 1), 10)
                continue
            if MIRRORED.match(low) and steps:  # "then do exactly the same in the opposite direction"
                c, m, gs = steps[-1]
                sides = [d for d in gs.directions if d in OPPOSITE] or (
                    [_side_default(m)] if any(_sided(p) for p in m.params) else [])
                if sides:
                    steps.append((clause, m, gs.model_copy(update={
                        "directions": [OPPOSITE.get(d, d) for d in gs.directions] or [OPPOSITE[sides[0]]]})))
                    continue
            facing_thing = FACE_THING.match(low)
            if facing_thing and "turn" in pickable:  # "the door is on your right ... end up facing the door"
                situation = " ".join(c for c, a in parts if not a)
                where = re.search(THING_SIDE.format(thing=re.escape(facing_thing.group("thing"))), situation, re.IGNORECASE)
                if where:
                    steps.append((clause, self._motif("turn"), Grounding(directions=[where.group("side").lower()],
                                                                         angles_deg=[90.0])))
                    continue
            turned = [st for st in steps if {"angle", "side"} <= _param_kinds(st[1]) and self._uses_group(st[1], "base")
                      and st[1].name not in self.holds and st[1].name not in self.undo_only]  # (a held look is undone)
            front = FACE_FRONT.match(low)
            if front and not turned:  # "look over your shoulder, then face the front again": the gaze comes back
                # (and "go back to facing forward" after facing someone: the base turns back to where it faced)
                oriented = [m for _, m, gs in steps if self._moves_gaze(m) and {"left", "right"} & set(gs.directions)]
                head_only = bool(oriented) and not self._uses_group(oriented[-1], "base")  # "head left ... face the front"
                facing = re.search(r"\b(?:fac(?:e|ing)|turn)\b", low) and "face_start_heading" in allowed and not head_only
                ahead = next((n for n in (("face_start_heading",) if facing else ()) + ("look_ahead", "look_forward")
                              if n in allowed), None)
                if ahead:
                    steps.append((clause, self._motif(ahead), ground(clause, self.robot)))
                    continue
            if (TURN_BACK.fullmatch(low) or front) and turned:  # "turn left, wait a moment, then turn back"
                _, motif, before = turned[-1]
                sides = [d for d in before.directions if d in ("left", "right")]
                other = {"left": "right", "right": "left"}[sides[0] if sides else _side_default(motif)]
                steps.append((clause, motif, before.model_copy(update={"directions": [other]})))
                continue
            started = WHERE_STARTED.search(low)
            if started and any(_sided(p) for st in steps[-2:] for p in st[1].params):
                # "sidestep half a metre left, beep, then sidestep back to where you started": the same move, mirrored
                c, m, gs = next(st for st in reversed(steps) if any(_sided(p) for p in st[1].params))
                sides = [OPPOSITE.get(d, d) for d in gs.directions if d in ("left", "right")]
                if sides and (m.name.split("_")[0] in low or not self._own_action(low) or low.split()[0] in m.name):
                    steps.append((clause, m, gs.model_copy(update={"directions": sides, "counts": []})))
                    continue
            same = {}  # "turn back by the same amount": the values of the step before, for the pick below
            if SAME.search(low) and steps:
                prev, own = steps[-1][2], ground(clause, self.robot)
                same = {k: getattr(prev, k) for k in ("angles_deg", "distances_m", "durations_s", "counts")
                        if getattr(prev, k) and not getattr(own, k)}
                that = re.search(r"\b(?:that|this|the)\s+same\s+(turn|move|movement|motion|step|glance|look)\b", low)
                if that:  # "make that same turn twice more": the last such step again, as many times as said
                    noun = {"movement": "move", "motion": "move", "step": ""}.get(that.group(1), that.group(1))
                    j = next((j for j in range(len(steps) - 1, -1, -1) if noun and noun in steps[j][1].name.split("_")),
                             len(steps) - 1)
                    more = re.search(r"\b(\w+)\s+more\s+times?\b|\b(once|twice|thrice)\s+more\b", low)
                    n = _times(more.group(1) or more.group(2)) if more else None
                    n = min(n or (own.counts[0][1] if own.counts else 1), 10)
                    steps += [steps[j]] * n
                    continue
            turns = ALTERNATE.match(low)
            both = ground(clause, self.robot) if turns else None
            if turns and not {"left", "right"} <= set(both.directions) and len(set(both.colours)) < 2:
                rest = turns.group("rest") or ""
                for j in range(k + 1, len(parts)):  # ", three of each, starting with the flash"
                    if not re.match(r"(?:and\s+)?(?:starting|beginning|\d+|one|two|three|four|five|six|twice|once)\b",
                                    parts[j][0].strip().lower()):
                        break
                    skip.add(j)
                    rest += ", " + parts[j][0].strip().lower()
                taken = self._taking_turns(turns, pickable, rest)
                if taken:  # "alternate a yellow flash and a beep, three of each, starting with the flash"
                    steps += taken
                    continue
            rel = RELATIVE.search(low)
            if rel and steps:  # "then go on for twice that distance", "glow green again, half as long this time"
                made = self._relative(clause, rel, steps, pickable)
                if made is not None:
                    if made[0]:
                        steps[-1] = made[1]
                    else:
                        steps.append(made[1])
                    continue
            if SAME_TIME.fullmatch(low):  # "nod twice and, at the same time, play the happy sound"
                alongside = True
                continue
            halfway = HALFWAY.match(low)
            if halfway and steps and (steps[-1][2].angles_deg or steps[-1][2].distances_m):
                # "beeping once when you're halfway round": the step before in two halves, this between them
                c, m, gs = steps.pop()
                half = gs.model_copy(update={"angles_deg": [a / 2 for a in gs.angles_deg],
                                             "distances_m": [d / 2 for d in gs.distances_m], "counts": []})
                act = _from_gerund(halfway.group("act").split()[0]) + halfway.group("act")[len(halfway.group("act").split()[0]):] \
                    if halfway.group("act").split()[0].endswith("ing") else halfway.group("act")
                act_g = ground(act, self.robot)
                between = self.pick(act, pickable, act_g)
                steps += [(c, m, half)] + ([(act, between, act_g)] if between is not None else []) + [(c, m, half)]
                continue
            setting_off = AS_YOU_START.match(low)
            if setting_off and steps and self._uses_group(steps[-1][1], "base"):
                # "beep as you set off", "play the happy sound just as you begin": at the start of the move before
                act = clause[:setting_off.end("act")]
                self._alongside(steps, act, ground(act, self.robot), allowed)
                continue
            if OWN_WORDS_DONE.fullmatch(low):
                continue  # "only when you've finished saying it": the words are said before the next step anyway
            if together_text and low.strip(" ,.") and low.strip(" ,.") in together_text:
                alongside = alongside or not together_first  # (each after the first goes with the one before)
                together_first = False
            at_once = SAME_MOMENT.search(low)
            if at_once and steps and at_once.start() > 0 and self._own_action(low[:at_once.start()].strip(" ,")):
                # "flash white and beep at the same moment": the beep with the flash, not after it
                clause, low = clause[:at_once.start()].strip(" ,"), low[:at_once.start()].strip(" ,")
                alongside = True
            back = LOOK_BACK.fullmatch(low.strip(" ,."))
            if back and steps and self._is_look(steps[-1]) and RETURNS.search(steps[-1][1].doc):
                # "look to your left and back to the front three times": the glance comes back by itself
                n = _times(back.group("n").split()[0]) if back.group("n") else 1
                steps += [steps[-1]] * (min(n or 1, 10) - 1)
                continue
            as_you = AS_YOU_DO_IT.search(low)
            if as_you and steps and as_you.start() > 0:  # "nod twice at the same time as you say it": with the step before
                clause, low = clause[:as_you.start()].strip(" ,"), low[:as_you.start()].strip(" ,")
                alongside = True
            concurrent = bool(CONCURRENT.match(low))
            during = low.startswith("while ")
            if during:
                clause, low = clause[6:].strip(), low[6:].strip()
            change = AT_THE_CHANGE.search(clause)
            if change and steps:  # "then blue for four, with a single beep right when the colour changes"
                what = change.group("what")
                clause, low = (clause[:change.start()] + clause[change.end():]).strip(" ,"), \
                    (low[:change.start()] + low[change.end():]).strip(" ,")
                what_g = ground(what, self.robot)
                between = self.pick(what, pickable, what_g)
                if between is not None and not re.search(r"[a-z]", low):  # (said after the colour it comes before)
                    steps.insert(len(steps) - 1, (what, between, what_g))
                    continue
                if between is not None:
                    steps.append((what, between, what_g))
            g = ground(clause, self.robot)
            if LIGHT_ON.search(low) and not g.colours and light is not None and "light" not in g.prohibited:
                g = g.model_copy(update={"colours": ["white"]})  # "keep a light on while you go past": lit, plain white
            elided = ELIDED_TIME.search(low)
            if elided and not g.durations_s and steps and steps[-1][2].durations_s:
                # "glow pink for two seconds and then blue for four": the unit of the time before
                g = g.model_copy(update={"durations_s": [float(_times(elided.group(1)) or elided.group(1))]})
            if during and steps and steps[-1][1].name in self.holds:
                # "keep your eyes on the floor while you say ...": done while the look is held, not beside it
                during, concurrent = False, False
                clause, low = re.sub(r"^you\s+", "", clause), re.sub(r"^you\s+", "", low)
            # ("turn a full circle, beeping three times while you turn": the turn said again, not a second turn)
            same_act = during and bool(steps) and self._uses_group(steps[-1][1], "base") and bool(MOVING_ALONG.fullmatch(low))
            acting_too = not same_act and (during or alongside) and bool(steps) and (self._own_action(low) or (
                "fade_light" in allowed and bool(FADE_OUT.search(low)))) and not CONSTRAINT.fullmatch(low)
            alongside = False
            if acting_too:  # "say 'hi' while you turn around": two steps at once, the one that can go on alone first
                self._alongside(steps, clause, g, allowed)
                continue
            on_off = ON_OFF.fullmatch(low)
            if on_off and steps and g.durations_s and self._light_only(steps[-1][1]):
                # "3 red flashes - 500 ms on, 500 ms off": each flash's time lit, and the dark between
                c, m, gs = steps[-1]
                key = "gaps_s" if on_off.group("which") == "off" else "durations_s"
                steps[-1] = (c if "each" in c else f"{c}, each", m, gs.model_copy(update={key: g.durations_s}))
                continue
            held_it = HOLD_IT.match(low)
            if held_it and g.durations_s and steps and not steps[-1][2].durations_s and "hold_still" in allowed and not (
                    "duration" in _param_kinds(steps[-1][1]) or any(p.unit == "s" for p in steps[-1][1].params)):
                # "lift your left front paw, hold it up for two seconds": a step with no time of its own, then held
                steps.append((clause, self._motif("hold_still"), Grounding(durations_s=g.durations_s)))
                continue
            if held_it and g.durations_s and steps and not steps[-1][2].durations_s and (
                    "duration" in _param_kinds(steps[-1][1]) or any(p.unit == "s" for p in steps[-1][1].params)):
                # "bow deeply, just the once, and hold it at the bottom for a second": how long the step before holds
                c, m, gs = steps[-1]
                update = {"durations_s": g.durations_s}
                if held_it.group("once") and not gs.counts:
                    update["counts"] = [("", 1)]
                steps[-1] = (f"{c}, {clause}", m, gs.model_copy(update=update))
                continue
            if steps and BACK_TO_NORMAL.fullmatch(low.strip(" ,.")) and not self._travels(steps[-1][1]) and re.search(
                    r"\b(?:back|again|settles?|returns?)\b", steps[-1][1].doc):
                continue  # "stretch up tall for three seconds, then drop back to your normal height": it does by itself
            if steps and RISE_AGAIN.fullmatch(low) and RISES.search(steps[-1][1].doc):
                continue  # "... before you straighten up": the bow before it rises again of itself
            hold_each = HOLD_EACH.match(low)
            if hold_each and g.durations_s and steps:  # "look up, then down, then left - hold each pose for 2 s"
                held = [j for j, (_, m, _) in enumerate(steps) if "duration" in _param_kinds(m)]
                for j in held:
                    c, m, gs = steps[j]
                    steps[j] = (c, m, gs.model_copy(update={"durations_s": g.durations_s}))
                if held:
                    continue
            if PACE_CHANGE.match(low) and steps and self._travels(steps[-1][1]):
                # "drive 1 m slowly, then speed up for the next metre": the same step again, at the other pace
                c, m, gs = steps[-1]
                faster = re.match(r"(?:and\s+|then\s+)*(?:speed\s+up|go\s+faster|faster|accelerate)", low) is not None
                far = g.distances_m or ([1.0] if re.search(r"\b(?:metre|meter)\b", low) else gs.distances_m)
                steps.append((clause, m, gs.model_copy(update={"pace": "fast" if faster else "slow", "distances_m": far})))
                continue
            if TOP_SPEED.fullmatch(low.strip(" ,")) and steps:  # "full spin to the right, as fast as you can"
                c, m, gs = steps[-1]
                steps[-1] = (f"{c}, {clause}", m, gs.model_copy(update={"pace": "top"}))
                continue
            if MIRROR_ALL.fullmatch(low) and steps:  # "turn 30 left, forward 50 cm, turn 30 right. Then mirror it."
                steps += [(c, m, gs.model_copy(update={"directions": [OPPOSITE.get(d, d) if d in ("left", "right") else d
                                                                      for d in gs.directions]}))
                          for c, m, gs in list(steps)]
                continue
            if concurrent and g.colours and light is not None and "light" not in g.prohibited:
                if steps and any(p.name == "color" for p in steps[-1][1].params) and not steps[-1][2].colours:
                    # "wake up gently, glowing a dim pink": the step's own light takes the colour
                    c, m, gs = steps[-1]
                    steps[-1] = (f"{c}, {clause}", m, gs.model_copy(update={
                        "colours": g.colours[:1], "brightness": gs.brightness or g.brightness}))
                    continue
                if steps and not any(p.name == "color" for p in steps[-1][1].params):
                    steps.insert(len(steps) - 1, (clause, light, g))
                else:
                    steps.append((clause, light, g))
                continue
            # "turning left at each corner", "facing the same way": a participle tells how the step before is done
            manner = bool(steps) and bool(re.match(r"^(?:still\s+|all\s+the\s+while\s+)?[a-z]{3,}ing\b", low)) and not low.startswith("bring")
            # "politely", "slowly and quietly": an adverb alone says how the step before is done
            manner = manner or (bool(steps) and bool(re.fullmatch(r"(?:[a-z]{3,}ly\b\s*(?:and\s+)?)+", low))
                                and low.split()[0] not in ("only", "early", "family", "reply", "apply", "fly"))
            # "blink twice in red, then three times in green": a count with values of its own is a step, its verb
            # elided
            repeat = bool(re.match(r"(?:twice|once|thrice|\d+\s+times|(?:one|two|three|four|five|six)\s+times)\b",
                                   low)) and bool(g.colours or g.sounds or g.speech or g.directions) and bool(verb)
            # "turn 45 degrees left, then 90 degrees to your right": an amount for a step that has its own already is
            # a step of its own, its verb elided
            amount = AMOUNT_ONLY.fullmatch(low)
            if amount and steps and not repeat:  # "creep forward - at most 1 m - then ...": how far the step goes
                c, m, gs = steps[-1]
                kinds = _param_kinds(m)
                update = {k: v for k, v, kind in (("distances_m", g.distances_m, "distance"),
                                                  ("angles_deg", g.angles_deg, "angle"),
                                                  ("durations_s", g.durations_s, "duration"))
                          if v and not getattr(gs, k) and kind in kinds}
                if update:
                    steps[-1] = (f"{c}, {clause}", m, gs.model_copy(update=update))
                    continue
            if not repeat and bool(verb) and steps and re.match(r"(?:\d+(?:\.\d+)?|a\s+|an\s+|one|two|three|four|five|six|seven|"
                                                                r"eight|nine|ten|half|another)\b", low):
                prev_g = steps[-1][2]
                repeat = bool((g.angles_deg and prev_g.angles_deg) or (g.distances_m and prev_g.distances_m))
            if repeat:
                clause, low = f"{verb} {clause}", f"{verb} {clause}".lower()
                g = ground(clause, self.robot)
            elif (MODIFIER.match(low) or during or manner) and not (branch and len(steps) == branch_start):
                # "one second apart": it qualifies the step before (in the same branch)
                each = ground(clause, self.robot)
                if steps and re.search(r"\beach\b", low) and each.durations_s:
                    # "green, then yellow, then red, about a second each": every step of the run takes the time
                    for j in range(len(steps) - 1, -1, -1):
                        c, m, gj = steps[j]
                        if not self._light_only(m) and not (j == len(steps) - 1):
                            break
                        steps[j] = (c if EACH.search(c) else f"{c}, {clause}", m,  # (the time is each one's)
                                    gj.model_copy(update={"durations_s": each.durations_s}))
                    continue
                if steps:
                    last_clause, last_motif, last_g = steps[-1]
                    merged = ground(f"{last_clause}, {clause}", self.robot)
                    if last_g.speech and not merged.speech:  # "'hola', and nothing else"
                        merged = merged.model_copy(update={"speech": last_g.speech})
                    # values the step was given from outside its words (the whole way back) stay
                    merged = merged.model_copy(update={k: getattr(last_g, k) for k in ("distances_m", "angles_deg", "directions")
                                                       if getattr(last_g, k) and not getattr(merged, k)})
                    steps[-1] = (f"{last_clause}, {clause}", last_motif, merged)
                continue
            if low in _ADVERBS_ALONE:  # "..., still, with the lights off": no step of its own
                continue
            own_words = _words(clause)
            if steps and steps[-1][2].speech and own_words and own_words in _words(" ".join(steps[-1][2].speech)):
                continue  # "tell them it's on the second floor, next to the lifts": the words of the step before
            bare = len(low.split()) == 1 and low not in self._verbs  # "act surprised, then happy"
            # "give a beep and then a single nod": a noun that names a motif is a step of its own, not the verb before
            named = ELLIPTIC.match(low) and any(_names(_words(clause), m, verb=True) for m in self.motifs
                                                if m.name in pickable) and not re.search(
                rf"\b{re.escape(verb.lower())}", low) if verb else False
            if named:
                clause, low = f"give {clause}", f"give {low}"
                g = ground(clause, self.robot)
            elif (ELLIPTIC.match(low) or _COLOUR_ONLY.fullmatch(low) or bare) and verb:  # "glow green, then yellow"
                clause = f"{verb} {clause}"
                g = ground(clause, self.robot)
            elif clause.split() and not ELLIPTIC.match(low):
                light_verb = re.match(r"(?:have|take|give|do)\s+(?:a|an|another|one\s+more)\s+(?:quick\s+|little\s+|good\s+)?([a-z]+)", low)
                verb = light_verb.group(1) if light_verb else clause.split()[0]  # "have a look around": look
            quoted = re.fullmatch(r"""\s*(?:and\s+)?['"\u201c\u2018](.+)['"\u201d\u2019]\s*""", clause)
            if quoted and quoted.group(1).strip() in said:  # 'Repeat after me: "..."': the words on their own
                g = g.model_copy(update={"speech": [quoted.group(1).strip()]})
            if quoted and steps and any(p.name == "text" for p in steps[-1][1].params):
                g = g.model_copy(update={"speech": [quoted.group(1).strip()]})  # "say 'a', then 'b'"
                steps.append((clause, steps[-1][1], g))
                continue
            if CONSTRAINT.fullmatch(low):  # "stay where you are and glance left": a rule, not a step
                continue
            if (PAUSE.fullmatch(low) or GIVE_TIME.match(low)) and "hold_still" in allowed:  # "drive forward, stop, and beep"
                # ("give them five seconds in case they move": a wait)
                motif = self._motif("hold_still")
                steps.append((clause, motif, g))
                continue
            if not g.speech and said and re.match(r"(?:let\s+(?:them|him|her|everyone|the\s+\w+)\s+know|"
                                                  r"(?:tell|alert|warn)\s+(?:them|him|her|everyone|the\s+\w+)|"
                                                  r"(?:call|shout)\s+(?:after|out\s+to|to)\s+(?:them|him|her|the\s+\w+)|"
                                                  r"(?:get|catch|attract)\s+(?:their|his|her)\s+attention)"
                                                  r"(?:\s+before\s+(?:they|he|she)(?:'re|'s|\s+(?:is|are))?\s+(?:gone|away|out\s+of\s+\w+))?"
                                                  r"(?:\s+(?:straight|right)\s+away|\s+at\s+once|\s+now|\s+\w+ly)?$", low):
                g = g.model_copy(update={"speech": said})  # "... left their umbrella. Let them know": what they left
            if RESPOND.match(low) and re.search(r"\b(?:when|once|after|if)\s+(?:they|he|she|the\s+\w+)\s+asks?\b", low) \
                    and {"wait_for_question", "nod"} <= allowed:
                # "answer when they ask you a question": wait for the question, then answer it (a nod says yes to
                # any of them, words or not)
                steps += [(clause, self._motif("wait_for_question"), Grounding()), (clause, self._motif("nod"), g)]
                continue
            if re.match(r"(?:\w+ly\s+)?(?:answer|reply|respond)\b", low) and k + 1 < len(parts):
                # "when they ask whether you got it, answer honestly, using only your body: you didn't": the
                # answer the rest of the sentence gives, as a gesture (no: a shake of the head; yes: a nod)
                said_back = [c.strip().lower() for c, _ in parts[k + 1:k + 3]]
                answer = "shake_head" if any(ANSWER_NO.search(c) for c in said_back) else "nod" if any(
                    ANSWER_YES.search(c) for c in said_back) else None
                if answer in allowed:
                    steps.append((clause, self._motif(answer), ground(clause, self.robot)))
                    skip.update(j for j in range(k + 1, min(k + 3, len(parts)))
                                if ANSWER_NO.search(parts[j][0].lower()) or ANSWER_YES.search(parts[j][0].lower())
                                or re.match(r"(?:using|with)\s+(?:only\s+|just\s+)?(?:your|its)\s+(?:body|head|gestures?)",
                                            parts[j][0].strip().lower()))
                    continue
            if RESPOND.match(low):  # "Someone waves at you. Respond without a sound.": what the norm calls for
                reaction = self.react(instruction, allowed)
                if reaction:
                    steps += [step for step in reaction if all(step[1].name != m.name for _, m, _ in steps)]
                    continue
            # "thank them as you go past": get past, then the step; "see them off as they leave": once they set off
            for trigger, first in ((PASSING, "get_past"), (LEAVING, "wait_until_leaving")):
                m = trigger.search(low)
                if m and first in allowed:
                    steps.append((m.group(0), self._motif(first), Grounding()))
                    clause = (clause[:m.start()] + clause[m.end():]).strip(" ,")
                    low = clause.lower()
                    g = ground(clause, self.robot)
            if same:
                g = g.model_copy(update=same)
            if g.speech and said:  # words the clause split cut short ("tell them it's on the second floor, next to ...")
                # (and words the whole instruction says more fully: "the editor, Mrs Patel ... ask her by name to let
                # you through": with her name; "thinking you're a taxi. Let her know you're not one": not a taxi)
                g = g.model_copy(update={"speech": [next((w for w in said if len(w) > len(s) and (
                    _words(w).startswith(_words(s)) or (not quoted_in(clause) and (_words(w).endswith(_words(s)) or (
                        re.search(r"\bnot one\b", _words(s)) and _words(w).startswith(
                            _words(s).split("not one")[0] + "not")))))), s) for s in g.speech]})
            if light is not None and g.colours and LIGHT_TO.fullmatch(low):
                # "turn your light green", "make it yellow": the light itself, in that colour
                steps.append((clause, light, g))
                continue
            gone = UNTIL_LEAVES.search(low)
            if gone and gone.start() > 0 and "wait_until_leaving" in allowed and not re.match(
                    r"(?:just\s+)?(?:wait|stay|keep|remain|watch|look|hold|follow|don't|do\s+not|never)\b", low):
                # "sit nicely for them until they walk off": the step, then as it is until they set off
                act = re.sub(r"\s+for\s+(?:them|him|her)$", "", clause[:gone.start()].strip(" ,"), flags=re.IGNORECASE)
                act_g = ground(act, self.robot)
                first = self.pick(act, pickable, act_g)
                if first is not None and not first.name.startswith(("wait_", "await_")):
                    steps += [(act, first, act_g), (clause, self._motif("wait_until_leaving"), Grounding(still=True))]
                    continue
            counting = COUNT_TO.search(low)
            if counting and "beep" in pickable and not any(_speaks(self.by_name[a]) for a in pickable if a in self.by_name):
                # "count to three for them", without a voice: that many beeps
                n = min(_times(counting.group(1)) or 3, 10)
                steps.append((clause, self._motif("beep"), Grounding(counts=[("beep", n)], sounds=["beep"])))
                continue
            unit_before = ELIDED_DISTANCE.search(low)
            went = next((st for st in reversed(steps) if st[2].distances_m), None)
            if unit_before and not g.distances_m and not g.durations_s and not g.angles_deg and went is not None:
                # "drive 50 centimetres with your light red, another 50 with it yellow": in the unit before
                said = re.search(r"(\d+(?:\.\d+)?)\s*(?:[a-z]+)", went[0].lower())
                if said and float(said.group(1)) > 0:
                    per = went[2].distances_m[0] / float(said.group(1))
                    g = g.model_copy(update={"distances_m": [round(float(unit_before.group(1)) * per, 3)]})
            motif = self.pick(clause, pickable, g)
            if UNTIL_GONE.search(low) and re.match(r"(?:and\s+|then\s+)*(?:wait|hold\s+on)\b", low) and \
                    "watch_person" in pickable:
                motif = self._motif("watch_person")  # "wait until they've turned the corner": watching them go, gone
            if g.distances_m and re.search(r"\b(?:another|a\s+further|one\s+more|a\s+last|the\s+last|a\s+final)\b", low) and not {
                    "forward", "backward", "left", "right"} & set(g.directions):
                # "drive half a metre, turn, then drive another half metre": the same kind of move as before
                before = next((st[1] for st in reversed(steps) if "distance" in _param_kinds(st[1])), None)
                motif = before or motif
            if motif is not None and g.distances_m and any(p.name == "radius" for p in motif.params) and re.search(
                    r"\b(?:across|wide|in\s+diameter|diameter)\b", low):  # "a circle a metre across": half of it
                g = g.model_copy(update={"distances_m": [round(g.distances_m[0] / 2, 3)]})
            if motif is not None and motif.name == "drive_backward" and not g.distances_m and WHOLE_WAY.search(low):
                # "go forward 1.2 metres, then back up the whole way": as far back as it went forward
                out = sum(st[2].distances_m[0] for st in steps if st[1].name == "drive_forward" and st[2].distances_m)
                if out > 0:
                    g = g.model_copy(update={"distances_m": [out]})
            if UNTIL_NEAR.search(low) and "approach_person" in pickable:
                motif = self._motif("approach_person")  # up to them, stopping at the stated distance
            if motif is not None:
                if g.colours and light is not None and "light" not in g.prohibited and motif.name != light.name \
                        and not any(p.name == "color" for p in motif.params):
                    # "turn right with your light red": the light comes on in that colour as the step starts
                    steps.append((clause, light, Grounding(colours=g.colours[:1], light_pattern=g.light_pattern)))
                if re.search(r"\balternat", low) and {"left", "right"} <= set(g.directions):
                    # "alternate left and right glances four times": that many, one side after the other
                    sided = motif if any(_sided(p) for p in motif.params) else next(
                        (self._motif(n) for n in ("glance", "turn") if n in pickable and (
                            n == "turn" or re.search(r"\b(?:glanc|look|peek|eye)", low))), None)
                    if sided is not None:
                        order = sorted(("left", "right"), key=lambda d: low.index(d))
                        n = min(g.counts[0][1] if g.counts else 2, 12)
                        steps += [(clause, sided, g.model_copy(update={"directions": [order[j % 2]],
                                                                       "counts": [("", 1)]})) for j in range(n)]
                        continue
                flashing = "blink_light" if "blink_light" in pickable else None
                if re.search(r"\balternat", low) and len(g.colours) >= 2 and flashing and "times" not in {
                        p.name for p in motif.params}:
                    motif = self._motif(flashing)  # "alternate your light between blue and orange": flashes in turn
                if re.search(r"\balternat", low) and len(g.colours) >= 2 and {"color", "times"} <= {
                        p.name for p in motif.params}:
                    for j in range(k + 1, len(parts)):  # ", starting with blue and showing each colour three times"
                        if not re.match(r"(?:and\s+)?(?:starting|beginning|showing|each|\d+\s+times|(?:one|two|three|four|"
                                        r"five|six)\s+times|twice|flashing|blinking)\b", parts[j][0].strip().lower()):
                            break
                        skip.add(j)
                        low = f"{low}, {parts[j][0].strip().lower()}"
                        g = g.model_copy(update={"counts": g.counts or ground(parts[j][0], self.robot).counts})
                    # "flash red and blue alternately four times": one flash of each colour in turn ("showing each
                    # colour three times": three of each)
                    each = re.search(r"\b(?:each|apiece|of\s+each|every\s+colou?r)\b", low)
                    n = min(g.counts[0][1] * (len(g.colours) if each and g.counts else 1) if g.counts
                            else 2 * len(g.colours), 12)
                    steps += [(clause, motif, g.model_copy(update={
                        "colours": [g.colours[j % len(g.colours)]], "counts": [(g.counts[0][0] if g.counts else "", 1)]}))
                        for j in range(n)]
                    continue
                split_in = IN_STEPS.search(low)
                if split_in and (g.angles_deg or g.distances_m):  # "turn 120 degrees in two equal steps"
                    n = min(_times(split_in.group("n")) or 1, 10)
                    g = g.model_copy(update={"angles_deg": [round(a / n, 3) for a in g.angles_deg],
                                             "distances_m": [round(d / n, 3) for d in g.distances_m],
                                             "counts": [("", n)]})
                steps.append((clause, motif, g))
                if len(g.durations_s) == 1 and "hold_still" in allowed and motif.name != "hold_still" and not (
                        _param_kinds(motif) & {"duration", "distance"}) and not any(p.unit == "s" for p in motif.params) \
                        and not _turn_speed(motif):  # ("rotate right for three seconds": the turn's own time)
                    # "lie down for two seconds": the step has no time of its own, so the pose is held that long
                    steps.append((f"hold it for {g.durations_s[0]:g} s", self._motif("hold_still"),
                                  Grounding(durations_s=g.durations_s)))
        if release is not None:
            steps += release[1]
        # "make a half turn, sounding the alert twice while you're turning": the sounds spread over the move
        steps = [st for c, m, g in steps for st in (self._signalled_along(c, m, g, allowed) or [(c, m, g)])]
        steps = self._repeated(steps)
        quick = self.by_name.get("play_sound")
        if together_text and quick is not None and "play_sound" in allowed:
            # (the first of the steps listed to start together, a sound, starts them without waiting for itself)
            steps = [(c, quick, g) if c.lower().strip(" ,.") in together_text and g.sounds and not g.speech
                     and len(g.sounds) == 1 and self._uses_group(m, "sound") and m.group == "motif" and not (
                         self._uses_group(m, "base") or self._moves_gaze(m)) else (c, m, g) for c, m, g in steps]
        # "reverse one metre, beeping every half second": a sound at each stretch of the way
        steps = [st for c, m, g in steps for st in (self._sounded_along(c, m, g, allowed) or [(c, m, g)])]
        if branch:
            steps[marked:] = [(c, m, gs.model_copy(update={"when": branch})) for c, m, gs in steps[marked:]]
        # "count down out loud: 'three', 'two', 'one'": a telling without words of its own, the quoted words after it
        # are what it says
        steps = [st for j, st in enumerate(steps) if not (
            j + 1 < len(steps) and not st[2].speech and _speaks(st[1]) and _speaks(steps[j + 1][1])
            and steps[j + 1][2].speech and re.search(r"[\"\u201c']", steps[j + 1][0]))]
        if NO_CHASE.search(unquoted(instruction)) and "go_to_person" in allowed:
            steps = [(c, self._motif("go_to_person"), gs) if m.name in CHASING else (c, m, gs) for c, m, gs in steps]
        if first_guarded is not None and first_guarded < len(steps):
            c, m, gs = steps[first_guarded]
            steps[first_guarded] = (c, m, gs.model_copy(update={"only_if_near_m": only_if_near}))
        # "pivot left with your light pulsing green, only while you pivot": the light goes off when the step ends
        lit = [j for j, (_, m, _) in enumerate(steps) if self._light_only(m) and not m.blocking]
        if re.search(r"\bonly\s+(?:while|as\s+long\s+as|during|when)\b", unquoted(instruction).lower()) and lit and \
                lit[-1] + 1 < len(steps) and "lights_off_now" in allowed and not any(
                self._uses_light(m) for _, m, _ in steps[lit[-1] + 1:]):
            steps.insert(lit[-1] + 2, ("the light off as that step ends", self._motif("lights_off_now"), Grounding()))
        # "glow a steady cyan, then let it pulse": a light step that names no colour keeps the one before ("double
        # blink in green: two short flashes": the instruction's one colour, where no step names it)
        shown = whole.colours[0] if len(set(whole.colours)) == 1 and not any(gs.colours for _, _, gs in steps) else ""
        for j, (c, m, gs) in enumerate(steps):
            if gs.colours:
                shown = gs.colours[-1]
            elif shown and self._light_only(m) and any(p.name == "color" for p in m.params):
                steps[j] = (c, m, gs.model_copy(update={"colours": [shown]}))
        # "follow them with your eyes until they've gone round the corner": a watch as long as a walk out of sight
        steps = [(c, m, gs.model_copy(update={"durations_s": [WATCH_UNTIL_GONE_S]}))
                 if UNTIL_GONE.search(c) and not gs.durations_s and self._moves_gaze(m) and "duration" in _param_kinds(m)
                 else (c, m, gs) for c, m, gs in steps]
        # "listen and nod along": one listening step, the nodding one
        steps = [st for j, st in enumerate(steps) if not (st[1].name == "let_them_finish" and j + 1 < len(steps)
                                                           and steps[j + 1][1].name == "listen_and_nod")]
        # a step that listens for itself (repeat_back) needs no wait for the question before it
        steps = [st for j, st in enumerate(steps) if not (st[1].name == "wait_for_question" and j + 1 < len(steps)
                                                           and self._listens(steps[j + 1][1]))]
        if steps and all(m.name in ("wait_for_question", "let_them_finish") for _, m, _ in steps):
            steps = []  # only waiting: what to do after is the situation's
        if not steps and NO_REACTION.search(unquoted(instruction)) and "hold_still" in allowed:
            # "don't react to it: no lights, no sounds": the situation is not answered; the robot stays as it is
            steps = [("no reaction", self._motif("hold_still"), Grounding(still=True))]
        steps = self._light_to_light_steps(steps, pickable) if steps else self.react(instruction, allowed)
        if steps and whole.unheard and "blink_light" in allowed and not any(
                self._light_only(m) for _, m, _ in steps):
            # they cannot hear: whatever else the robot does, it first gives a signal they can see
            steps.insert(0, ("a signal they can see", self._motif("blink_light"), Grounding()))
        for j in range(1, len(steps)):  # "lift your left front paw ... then put it down": the same paw
            c, m, gs = steps[j]
            raised = next((st for st in reversed(steps[:j]) if st[1].name == "raise_" + m.name[len("lower_"):]), None) \
                if m.name.startswith("lower_") else None
            if raised is not None and not {"left", "right"} & set(gs.directions):
                steps[j] = (c, m, gs.model_copy(update={"directions": [d for d in raised[2].directions
                                                                        if d in ("left", "right")]}))
        out = []
        for j, (c, m, gs) in enumerate(steps):  # "show a yellow light while they're crossing": on until they are across
            out.append((c, m, gs))
            during_them = WHILE_THEY.search(c)
            if during_them and self._light_only(m) and not gs.durations_s:
                verb = during_them.group("verb").lower()
                waiter = "let_them_finish" if re.match(r"talk|speak|tell|explain|chat|say|read", verb) else \
                    "let_them_pass" if re.match(r"cross|pass|walk|go|stroll|feel|make|get|com", verb) else None
                nxt = steps[j + 1][1].name if j + 1 < len(steps) else ""
                if waiter in allowed and nxt != waiter:
                    out.append((c, self._motif(waiter), Grounding(still=True)))
            elif UNTIL_GONE.search(c) and self._light_only(m) and not gs.durations_s and "watch_person" in allowed and (
                    j + 1 >= len(steps) or steps[j + 1][1].name != "watch_person"):
                # "keep a light shining for them until they've turned the corner": lit while watching them go
                out.append((c, self._motif("watch_person"), Grounding(durations_s=[WATCH_UNTIL_GONE_S])))
        steps = self._averted(out, allowed)
        steps = self._looked_with(instruction, steps, allowed)
        steps = self._after_reading(instruction, steps, allowed)
        hues = "|".join(COLORS)
        listed = re.compile(rf"\s*\(?\s*(?:(?:{hues})\s*(?:,|and|then|,\s*and|,\s*then)\s*)+(?:{hues})\s*\)?\s*[.,]?\s*", re.IGNORECASE)
        out = []
        for c, m, gs in steps:  # "(red, orange, ..., blue and purple)": the last two of a list of colours, one each
            if len(gs.colours) >= 2 and listed.fullmatch(c) and any(p.name == "color" for p in m.params):
                out += [(c, m, gs.model_copy(update={"colours": [h]})) for h in gs.colours]
            else:
                out.append((c, m, gs))
        steps = out
        out = []
        for c, m, gs in steps:  # "five flashes in all, alternating red and blue": one flash of each colour in turn
            if re.search(r"\balternat", c, re.IGNORECASE) and len(set(gs.colours)) >= 2 and {"color", "times"} <= {
                    p.name for p in m.params}:
                n = min(gs.counts[0][1] if gs.counts else 2 * len(gs.colours), 12)
                out += [(c, m, gs.model_copy(update={"colours": [gs.colours[j % len(gs.colours)]],
                                                     "counts": [(gs.counts[0][0] if gs.counts else "", 1)]}))
                        for j in range(n)]
            else:
                out.append((c, m, gs))
        steps = out
        each_pose = IN_EACH_POSE.search(instruction)
        if each_pose and steps and "hold_still" in allowed:  # "sit, then lie down (about two seconds in each pose)"
            held = ground(each_pose.group(0), self.robot).durations_s
            if held:
                out = []
                for c, m, gs in steps:
                    if "duration" in _param_kinds(m) or any(p.unit == "s" for p in m.params):
                        out.append((c, m, gs if gs.durations_s else gs.model_copy(update={"durations_s": held})))
                    else:
                        out += [(c, m, gs), (each_pose.group(0), self._motif("hold_still"), Grounding(durations_s=held))]
                steps = out
        return steps

    def _taking_turns(self, turns: re.Match, pickable: set[str], rest: str) -> list:
        """Two different steps one after the other, as many of each as said ("three of each", "four times"),
        starting with the one said to start; [] when they are not two different motifs (colours take turns in the
        light step, sides in a glance)."""
        said = [turns.group("a"), turns.group("b")]
        grounded = [(c, ground(c, self.robot)) for c in said]
        made = [(c, self.pick(c, pickable, g), g) for c, g in grounded]
        if any(m is None for _, m, _ in made) or made[0][1].name == made[1][1].name:
            return []
        rest = rest.lower()
        count = re.search(r"\b(\d+|one|two|three|four|five|six)\s+(?:of\s+each|each|times?\s+each|times?)\b|\b(twice|once)\b", rest)
        n = min((_times(count.group(1)) if count.group(1) else 2 if count.group(2) == "twice" else 1) if count else 2, 10)
        first = re.search(r"\b(?:starting|beginning|start|begin)\s+with\s+(?:the\s+|a\s+|an\s+)?(\w+)", rest)
        if first and first.group(1) in said[1].lower() and first.group(1) not in said[0].lower():
            made.reverse()
        one = [("", 1)]
        return [(c, m, g.model_copy(update={"counts": one})) for _ in range(n) for c, m, g in made]

    def _relative(self, clause: str, rel: re.Match, steps: list, pickable: set[str]):
        """A step measured against an earlier one ("twice that distance", "half as long this time"): (whether it
        changes the step before, the step), or None when no earlier step has such a value."""
        factor = RELATIVE_FACTORS[re.sub(r"\s+", " ", rel.group("f").lower())]
        word = (rel.group("as") or rel.group("what") or "").lower()
        kinds = (["distances_m", "angles_deg"] if word in ("far", "distance", "wide") else
                 ["durations_s"] if word in ("long", "time", "length") else ["distances_m", "angles_deg", "durations_s"])
        rest = (clause[:rel.start()] + " " + clause[rel.end():]).strip(" ,")
        rest = re.sub(r"^(?:(?:and|then|but)\s+)+|\b(?:this\s+time|as\s+before|again)\b|\s*\b(?:for|by)\s*$", " ", rest,
                      flags=re.IGNORECASE).strip(" ,")
        alone = not re.search(r"[a-z]", rest, re.IGNORECASE)
        target = None if GO_ON.fullmatch(rest.lower()) else steps[-1][1] if alone else self.pick(rest, pickable)
        for kind in kinds:
            j = next((j for j in range(len(steps) - 1, -1, -1) if getattr(steps[j][2], kind)
                      and (target is None or steps[j][1].name == target.name)), None)
            if j is None:
                continue
            value = [round(getattr(steps[j][2], kind)[0] * factor, 3)]
            if alone:
                c, m, gs = steps[-1]
                return True, (f"{c}, {clause}", m, gs.model_copy(update={kind: value}))
            own = ground(rest, self.robot)
            base = steps[j][2].model_copy(update={k: v for k, v in own.model_dump().items()
                                                  if v and k in ("directions", "colours", "pace", "counts")})
            return False, (clause, target or steps[j][1], base.model_copy(update={kind: value}))
        return None

    def react(self, instruction: str, allowed: set[str]) -> list[tuple[str, Skill, Grounding]]:
        """For an instruction that only describes a situation: the response its social norm calls for, the steps
        of the reaction (genem/pipeline/social/reactions.toml) each sentence's person's act names ("a; b": two)."""
        steps: list[tuple[str, Skill, Grounding]] = []
        for clause, acting in clauses(instruction):
            if acting:
                continue
            low = unquoted(clause).lower()
            respond = next((r for pattern, r in _reactions() if re.search(pattern, low)), "")
            for part in filter(None, (p.strip() for p in respond.split(";"))):
                g = ground(part, self.robot)
                motif = self.pick(part, allowed, g)
                if motif is not None and all(m.name != motif.name for _, m, _ in steps):
                    steps.append((part, motif, g))
        return steps

    def _own_action(self, low: str) -> bool:
        """The clause names an action of its own ("you turn around", "play the happy sound")."""
        words = re.sub(r"^(?:you\s+|to\s+)", "", low).split()
        if not words:
            return False
        w = words[0]  # "beeping", "waving", "nodding": the verb's own form
        return any(v in self._verbs for v in (w, w[:-3], w[:-3] + "e", w[:-4]) if v) if w.endswith("ing") \
            else w in self._verbs

    def _held_look_step(self, instruction: str, clause: str, low: str, k: int, parts: list, steps: list,
                        allowed: set[str]) -> tuple[str, str, tuple[int, list] | None, bool] | None:
        """A look held while something else happens (see genem.pipeline.held_looks), added to ``steps``: returns
        the clause left to plan, in lower case too, the undo due once the next step is made (or None), and whether
        the clause is done with; None when the clause holds no look."""
        if not self.holds:
            return None
        nxt = parts[k + 1][0].strip().lower() if k + 1 < len(parts) else ""
        before = steps[-1] if steps else None
        looked_before = before is not None and self._is_look(before)
        there = LOOKING_THERE.search(clause)
        # ("look left for 2.5 s while glowing blue": a look with a time of its own goes on beside a light as it is)
        with_look = re.match(r"(?:while|whilst)\s+(?!.*\b(?:they|he|she|someone|people|them|her|him)\b)", low) and \
            not GAZE_DURING.match(low) and before is not None and not before[2].durations_s and not (
                re.match(r"(?:while|whilst)\s+(?:glowing|shining|lit|lighting|showing|keeping\s+(?:your|the)\s+light)", low))
        if there and there.start() == 0:  # "while you're looking there": the look before it is held
            if looked_before and nxt:  # ("look right and, while you look there, blink blue"): for the next step
                made = held_look(before[0], before[2], self.by_name, self.holds, allowed)
                if made:
                    steps[-1:] = made[0]
                    return clause, low, (len(steps), made[1]), True
            if len(steps) >= 2 and self._is_look(steps[-2]):  # ("look right, play a chime while you're looking there")
                made = held_look(steps[-2][0], steps[-2][2], self.by_name, self.holds, allowed)
                if made:
                    done = steps.pop()
                    steps[-1:] = [*made[0], done, *made[1]]
                    return clause, low, None, True
        if looked_before and ((there and there.start() > 0) or with_look):
            # "look over your right shoulder, play a chime while you're looking there": the look before is held
            made = held_look(before[0], before[2], self.by_name, self.holds, allowed)
            if made:
                steps[-1:] = made[0]
                rest = clause[:there.start()].strip(" ,") if there and there.start() > 0 else \
                    re.sub(r"^(?:while|whilst)\s+(?:you\s+)?", "", clause.strip(), flags=re.IGNORECASE)
                return rest, rest.lower(), (len(steps), made[1]), False
        gazing = WITH_GAZE.search(clause)
        if gazing and gazing.start() > 0:  # "beep twice with your head turned right": held for the rest
            rest = clause[:gazing.start()].strip(" ,")
            made = held_look(gazing.group(0), ground(gazing.group(0), self.robot), self.by_name, self.holds, allowed,
                             self._moves_base, travelling=bool(re.search(TRAVEL_WORDS, rest, re.IGNORECASE)))
            if made:
                steps += made[0]
                return rest, rest.lower(), (len(steps), made[1]), False
        keeping = KEEP_GAZE.match(low) and re.match(r"(?:while|whilst|as)\s+(?!(?:they|he|she|someone|people|the\s+\w+)\b)",
                                                   nxt)
        if not (keeping or GAZE_DURING.match(low) or (LOOK_VERB.match(low) and BOTH_WAYS.search(low))):
            return None  # (grounded below only when the clause holds a look)
        g = ground(clause, self.robot)
        if keeping:
            # "keep your eyes on the floor while you say ...": held until the next step is done
            made = held_look(clause, g, self.by_name, self.holds, allowed, self._moves_base,
                             travelling=bool(re.search(TRAVEL_WORDS, nxt)))
            if made:
                steps += made[0]
                return clause, low, (len(steps), made[1]), True
        if GAZE_DURING.match(low):
            made = held_look(clause, g, self.by_name, self.holds, allowed, self._moves_base,
                             travelling=bool(steps) and self._travels(steps[-1][1]))
            opening = re.search(r"(?:^|[.!?;:]\s*)" + re.escape(parts[k][0].strip()[:30]), instruction.strip())
            if made and steps and not opening:  # "nod twice while looking to your left": held around the step before
                done = steps.pop()
                steps += [*made[0], done, *made[1]]
                return clause, low, None, True
            if made and nxt:  # "while looking to your left, nod twice": held until the next step is done
                steps += made[0]
                return clause, low, (len(steps), made[1]), True
        if LOOK_VERB.match(low) and BOTH_WAYS.search(low):
            # "look down and to your left at the same time, hold it for two seconds": one look two ways, held
            made = held_look(clause, g, self.by_name, self.holds, allowed)
            if made and len(made[0]) == 2 and "hold_still" in allowed:
                steps += made[0]
                if HOLD_IT.match(nxt) and not g.durations_s:
                    return clause, low, (len(steps), made[1]), True
                steps.append((clause, self._motif("hold_still"), Grounding(durations_s=g.durations_s or [1.5])))
                steps += made[1]
                return clause, low, None, True
        return None

    def _after_reading(self, instruction: str, steps: list, allowed: set[str]) -> list:
        """The plan read as a whole once every clause has made its steps: a step the instruction takes as done
        ("once you're past him"), a move to a side or with a stop part of the way, colours in turn, a sound named
        as playing during a step, each of a clause's words said in turn, a light kept on for as long as it is meant
        to be."""
        passed = next((j for j, (c, _, _) in enumerate(steps) if ONCE_PAST.search(c)), None)
        if passed is not None and "get_past" in allowed and not any(self._travels(m) for _, m, _ in steps):
            # "ask him to let you by, and once you're past him, turn round and thank him": getting past comes first
            steps.insert(passed + 1, ("get past them", self._motif("get_past"), Grounding()))
        out = []
        for c, m, gs in steps:  # "back up one metre in all, stopping halfway for two seconds": there, a pause, the rest
            if m.name in ("drive_forward", "drive_backward") and {"left", "right"} & set(gs.directions) and \
                    gs.distances_m and "sidestep" in allowed and not re.search(
                        r"\b(?:turn|turning|face|facing|rotate|forwards?|ahead|backwards?|back|reverse)\b", c, re.IGNORECASE):
                out.append((c, self._motif("sidestep"), gs))  # "move about a metre to your left": sideways, same facing
                continue
            if STOP_PART_WAY.search(c) and self._travels(m) and gs.part_way and gs.durations_s and \
                    len(gs.distances_m) == 1 and "hold_still" in allowed and 0 < gs.part_way[0] < 1:
                far, f = gs.distances_m[0], gs.part_way[0]
                part = gs.model_copy(update={"durations_s": [], "part_way": [], "counts": []})
                out += [(c, m, part.model_copy(update={"distances_m": [round(far * f, 3)]})),
                        (c, self._motif("hold_still"), Grounding(durations_s=gs.durations_s[:1])),
                        (c, m, part.model_copy(update={"distances_m": [round(far * (1 - f), 3)]}))]
            else:
                out.append((c, m, gs))
        steps = out
        steps = self._coloured_in_turn(instruction, steps, allowed)
        sound = self.by_name.get("play_sound")
        if sound is not None and "play_sound" in allowed:  # "shake your head while the confused sound plays"
            out = []
            for c, m, gs in steps:
                plays = SOUND_PLAYS.search(c)
                if plays and not self._uses_group(m, "sound") and m.name != "play_sound" and (
                        not out or out[-1][1].name != "play_sound"):
                    out.append((c, sound, Grounding(sounds=[plays.group("s").lower()],
                                                    counts=[(plays.group("s").lower(), 1)])))
                out.append((c, m, gs))
            steps = out
        # "spell out 'robot' one letter at a time", "say 'three', 'two', 'one'": each of the clause's words in turn
        if sum(_speaks(m) for _, m, _ in steps) == 1:
            steps = [(c, m, gs.model_copy(update={"speech": [w]}) if len(gs.speech) > 1 and _speaks(m) else gs)
                     for c, m, gs in steps for w in (gs.speech if len(gs.speech) > 1 and _speaks(m) else [None])]
        light = self._light_skill(allowed)
        for j, (c, m, gs) in enumerate(steps):  # "glow green, wait four seconds, then chime and switch the light off":
            # lit until it is switched off, not for a glow's own few seconds
            off = next((k for k in range(j + 1, len(steps)) if steps[k][1].name in ("lights_off_now", "lights_off")
                        or self._uses_light(steps[k][1])), None)
            switched = off is not None and steps[off][1].name in ("lights_off_now", "lights_off") and off > j + 1
            # ("show a green light while you drive forward one metre": lit while it drives, not for a glow's time first)
            during_next = j + 1 < len(steps) and re.match(r"(?:while\s+)?you\s", steps[j + 1][0].strip(), re.IGNORECASE)
            if (switched or during_next) and \
                    light is not None and m.name != light.name and self._light_only(m) and not gs.durations_s and \
                    not gs.counts and gs.light_pattern in ("", "solid") and any(p.unit == "s" for p in m.params):
                steps[j] = (c, light, gs)
        out, lasting = [], False
        for c, m, gs in steps:  # "keep your light orange for just as long as the sound lasts": off once it is over
            out.append((c, m, gs))
            if lasting and not self._light_only(m):
                out.append(("the light off as it ends", self._motif("lights_off_now"), Grounding()))
                lasting = False
            elif AS_LONG_AS_IT.search(c) and self._light_only(m) and not gs.durations_s and "lights_off_now" in allowed:
                lasting = True
        return out

    def _averted(self, steps: list, allowed: set[str]) -> list:
        """"look away while they go by", "look away ... until they've finished": the look held (a hold motif) for
        as long as the wait that follows it, waited for without looking at them, then undone. A look away that
        comes back by itself would come back while they are still there, and a wait that watches them undoes it."""
        out, j = [], 0
        while j < len(steps):
            c, m, gs = steps[j]
            nxt = steps[j + 1] if j + 1 < len(steps) else None
            during_them = WHILE_THEY.search(c) or UNTIL_THEY.search(c)
            verb = during_them.group("verb").lower() if during_them else ""
            waiter = "let_them_finish" if re.match(r"talk|speak|tell|explain|chat|say|read|finish|done", verb) else \
                "let_them_pass" if re.match(r"cross|pass|walk|go|stroll|get|com|mak", verb) else None
            then_waits = nxt is not None and nxt[1].name in ("let_them_finish", "let_them_pass", "wait_until_leaving") \
                and re.match(r"\s*(?:and\s+)?(?:until|till)\b", nxt[0], re.IGNORECASE)
            if m.name == "look_away" and (waiter or then_waits):
                side = [d for d in gs.directions if d in ("left", "right")]
                if not side and "keep_eyes_off" in allowed:  # away from them, wherever they go
                    out.append((c, self._motif("keep_eyes_off"), gs.model_copy(update={"still": True})))
                    j += 2 if then_waits else 1
                    continue
                side = side or [_side_default(m)]
                made = held_look("look " + side[0], Grounding(directions=side[:1], angles_deg=gs.angles_deg[:1],
                                                              prohibited=gs.prohibited),
                                 self.by_name, self.holds, allowed)
                wait_with = nxt[1].name if then_waits else waiter
                if made is not None and wait_with in allowed:
                    # (at once, without first waiting for them and facing them: the look is away from them)
                    out += [(c, h, hg.model_copy(update={"still": True})) for _, h, hg in made[0]]
                    out.append((nxt[0] if then_waits else c, self._motif(wait_with), Grounding(still=True)))
                    out += made[1]
                    j += 2 if then_waits else 1
                    continue
            kept = KEEP_GAZE.match(c.strip()) and waiter and (waiter in allowed)
            made = held_look(c, ground(c, self.robot), self.by_name, self.holds, allowed) if kept else None
            if made is not None:  # "keep your head bowed while they speak, then raise it again once they've finished"
                out += [(c, h, hg.model_copy(update={"still": True})) for _, h, hg in made[0]]
                out.append((c, self._motif(waiter), Grounding(still=True)))
                out += made[1]
                j += 1
                while j < len(steps) and (steps[j][1].name == waiter or AHEAD_AGAIN.fullmatch(
                        steps[j][0].strip(" ,.")) or re.match(r"(?:and\s+|then\s+)*(?:raise|lift|bring)\s+(?:it|your\s+head)"
                                                             r"(?:\s+(?:back\s+)?up)?(?:\s+again)?\b", steps[j][0].strip())):
                    j += 1  # what the undo does already, and the wait it has had
                continue
            out.append((c, m, gs))
            j += 1
        return out

    def _coloured_in_turn(self, instruction: str, steps: list, allowed: set[str]) -> list:
        """"Nod three times, with your light red on the first nod, yellow on the second and green on the third": the
        counted step done one at a time, the light in each one's colour as it starts (the light steps the clauses
        made are replaced)."""
        light = self._light_skill(allowed)
        hues = "|".join(COLORS)
        said = {ORDINALS[o.lower()]: c.lower() for c, o in re.findall(
            rf"\b({hues})\s+(?:on|for|with|during|at)\s+the\s+({'|'.join(ORDINALS)})\b", unquoted(instruction), re.IGNORECASE)}
        if light is None or len(said) < 2:
            return steps
        counted = next((j for j, (_, m, gs) in enumerate(steps) if not self._light_only(m) and gs.counts
                        and gs.counts[0][1] >= max(said) and gs.counts[0][1] <= 10), None)
        if counted is None:
            return steps
        c, m, gs = steps[counted]
        n = gs.counts[0][1]
        ordinal = re.compile(rf"\b(?:{'|'.join(ORDINALS)})\b", re.IGNORECASE)
        out, shown = [], None
        for j, st in enumerate(steps):
            if j != counted and self._light_only(st[1]) and ordinal.search(st[0]):
                continue  # the colours are shown with each one below
            if j != counted:
                out.append(st)
                continue
            for k in range(1, n + 1):
                shown = said.get(k, shown)
                if shown:
                    out.append((c, light, Grounding(colours=[shown], alongside=True)))
                out.append((c, m, gs.model_copy(update={"counts": [(gs.counts[0][0], 1)]})))
        return out

    def _looked_with(self, instruction: str, steps: list, allowed: set[str]) -> list:
        """"Look down and play the sad sound": a look joined by "and" to a sound, words or a light is held while
        that step runs, then undone (a look that came back by itself would be over before the sound)."""
        low = unquoted(instruction).lower()
        out, j = [], 0
        while j < len(steps):
            c, m, gs = steps[j]
            nxt = steps[j + 1] if j + 1 < len(steps) else None
            if nxt is not None and self._is_look((c, m, gs)) and not self._uses_group(nxt[1], "base") and not \
                    self._moves_gaze(nxt[1]) and (self._uses_group(nxt[1], "sound") or _speaks(nxt[1]) or
                                                  self._light_only(nxt[1])) and \
                    f"{c.strip().lower()} and {nxt[0].strip().lower()}" in low:
                made = held_look(c, gs, self.by_name, self.holds, allowed)
                if made is not None:
                    out += made[0] + [nxt] + made[1]
                    j += 2
                    continue
            out.append((c, m, gs))
            j += 1
        return out

    def _alongside(self, steps: list, clause: str, g: Grounding, allowed: set[str]) -> None:
        """Add ``clause`` to run at the same time as the last step: words, a sound or a colour start first without
        waiting (say(wait=False), play_sound, the light); a motion beside words already planned goes after them,
        the words no longer waited for; otherwise one after the other."""
        own = {s.name: s for s in self.robot.skills if s.name in allowed}
        light = self._light_skill(allowed)
        fading = "fade_light" in allowed and bool(FADE_OUT.search(clause))  # a light that dims takes its time
        quick = ("say" if g.speech and "say" in own else "play_sound" if g.sounds and "play_sound" in own
                 else light.name if g.colours and light is not None and not fading else None)
        if quick is not None:
            steps.insert(len(steps) - 1, (clause, own[quick], g.model_copy(update={"alongside": True})))
            return
        last_clause, last_motif, last_g = steps[-1]
        motif = self._motif("fade_light") if fading else self.pick(re.sub(r"^you\s+", "", clause), allowed, g)
        if motif is None:
            return
        if last_g.speech and "say" in own:
            steps[-1] = (last_clause, own["say"], last_g.model_copy(update={"alongside": True}))
        steps.append((clause, motif, g))

    def _motif(self, name: str) -> Skill:
        return self.by_name[name]

    def _light_skill(self, allowed: set[str]) -> Skill | None:
        """The robot's own skill that lights its light in a colour (it does not wait)."""
        return next((s for s in self.robot.skills if s.group == "light" and s.name in allowed
                     and any(p.name == "color" for p in s.params) and not s.blocking), None)

    def _uses_group(self, m: Skill, group: str) -> bool:
        """The step is a skill of ``group`` or a motif that calls one."""
        return m.group == group or any(self.group_of.get(u) == group for u in self.uses.get(m.name, set()))

    def _sounded_along(self, clause: str, motif: Skill, g: Grounding, allowed: set[str]) -> list:
        """"Reverse one metre, beeping every half second": a move with a sound at a stated interval is cut into
        stretches that long, each begun with the sound (which plays on while the robot moves); [] otherwise."""
        sound = self.by_name.get("play_sound")
        if sound is None or "play_sound" not in allowed or not (g.sounds and g.gaps_s and len(g.distances_m) == 1) \
                or not self._travels(motif) or "sound" in g.prohibited:
            return []
        dist = next((p for p in motif.params if p.name in ("metres", "distance")), None)
        speed = next((p for p in motif.params if p.name == "speed" and p.unit == "m/s"), None)
        if dist is None or speed is None or not speed.default:
            return []
        n = max(2, min(12, round(g.distances_m[0] / float(speed.default) / max(g.gaps_s[0], 0.2))))
        stretch = g.model_copy(update={"distances_m": [round(g.distances_m[0] / n, 3)], "sounds": [], "gaps_s": [],
                                       "counts": []})
        beep = Grounding(sounds=g.sounds[:1], counts=[(g.sounds[0], 1)])
        return [(clause, sound, beep), (clause, motif, stretch)] * n

    def _signalled_along(self, clause: str, motif: Skill, g: Grounding, allowed: set[str]) -> list:
        """"Drive forward one metre, saying 'Coming through' twice on the way", "make a half turn, sounding the alert
        twice while you're turning": a move or turn with a sound or words said along it (a gerund after the move)
        is cut into as many equal stretches as times said, each begun with the sound or the words (which go on
        while the robot moves); [] otherwise."""
        along = SIGNAL_ALONG.search(clause)
        if along is None or along.start() == 0 or not (g.sounds or g.speech) or not self._uses_group(motif, "base") \
                or g.gaps_s:  # (a sound at a stated interval: _sounded_along)
            return []
        amount = next((p for p in motif.params if p.unit in ("m", "deg")), None)
        if amount is None:
            return []
        stated = (g.distances_m if amount.unit == "m" else g.angles_deg)[:1] or [float(amount.default or 0)]
        n = next((k for a, k in g.counts if a in ("sound", "say", "beep", "chime", "")), 1)
        if not 1 <= n <= 6 or not stated[0]:
            return []
        if g.speech and "say" in allowed:
            signal = (clause, self._motif("say"), Grounding(speech=g.speech[:1], alongside=True))
        elif g.sounds and "play_sound" in allowed:
            signal = (clause, self._motif("play_sound"), Grounding(sounds=g.sounds[:1], counts=[(g.sounds[0], 1)]))
        else:
            return []
        key = "distances_m" if amount.unit == "m" else "angles_deg"
        stretch = g.model_copy(update={key: [round(stated[0] / n, 3)], "sounds": [], "speech": [], "counts": []})
        return [signal, (clause, motif, stretch)] * n

    def _repeated(self, steps: list) -> list:
        """"Look to your right and back again, twice": a step counted more than once whose motif has no count of its
        own is made that many times (the count must be of the step itself: "turn left with three beeps" is not)."""
        out = []
        for c, m, g in steps:
            n = g.counts[0][1] if len(g.counts) == 1 else 1
            what = g.counts[0][0] if g.counts else ""
            own = not what or what in m.name.split("_") or (what in ("look", "glance") and self._moves_gaze(m))
            if 1 < n <= 10 and own and "count" not in _param_kinds(m) and m.group == "motif" and not m.name.startswith(
                    ("wait_", "await_", "hold_")):
                out += [(c, m, g.model_copy(update={"counts": [(what, 1)]}))] * n
            else:
                out.append((c, m, g))
        return out

    def _is_look(self, step: tuple) -> bool:
        """The step is a look said as one ("look over your right shoulder"), not yet held."""
        return self._moves_gaze(step[1]) and not self._travels(step[1]) and bool(LOOK_VERB.match(step[0].strip())) \
            and step[1].name not in self.holds

    def _moves_base(self, m: Skill) -> bool:
        return self._uses_group(m, "base")

    def _travels(self, m: Skill) -> bool:
        """The step goes somewhere: a base skill (or a motif calling one) that does more than turn in place."""
        called = self.uses.get(m.name, set()) if m.group == "motif" else {m.name}
        return any(self.group_of.get(u) == "base" and not turns_in_place(self.robot.skill(u)) for u in called
                   if self.robot.skill(u) is not None)

    def _moves_gaze(self, m: Skill) -> bool:
        return self._uses_group(m, "head" if "head" in self.group_of.values() else "body")

    def _for_someone(self, name: str) -> bool:
        """The motif moves the robot to or with a person (approach_person, follow_person): named so, or it turns or
        drives to them and its summary says it is for someone."""
        m = self.by_name.get(name)
        first = (m.doc or "").strip().splitlines()[0].lower() if m is not None and m.doc else ""
        sensing = {"face_person", "navigate_to_person"}  # it moves the base to or with them
        return "person" in name or (bool(self.uses.get(name, set()) & sensing) and bool(
            re.search(r"\b(?:person|person's|someone|someone's|people|them|their)\b", first)))

    def _listens(self, step: Skill) -> bool:
        """The step waits on the person's words itself (it listens, or its docstring says it takes a question)."""
        return "listen" in self.uses.get(step.name, set()) or bool(
            re.search(r"\b(?:listens?|questions?)\b", (step.doc or "").lower()))

    def _uses_light(self, step: Skill) -> bool:
        return self._uses_group(step, "light")

    def _light_to_light_steps(self, steps: list, pickable: set[str]) -> list:
        """"Get up, then glow a dim white": where the plan has light steps of its own, a step that says nothing of
        the light takes a motif that leaves the light alone (wake_up's own brightening would come first)."""
        if not any(self._light_only(m) for _, m, _ in steps):
            return steps
        dark = {n for n in pickable if not self._uses_light(self._motif(n))} if pickable else set()
        out = []
        for clause, motif, g in steps:
            if not self._light_only(motif) and self._uses_light(motif) and not g.colours \
                    and not _names(_words(clause), motif, verb=True):
                motif = self.pick(clause, dark, g) or motif  # (a motif the clause names outright stays)
            out.append((clause, motif, g))
        return out

    def _light_only(self, step: Skill) -> bool:
        """The step only changes the light (a light skill, or a motif that calls nothing else)."""
        if step.group == "light":
            return True
        used = self.uses.get(step.name, set()) - {"wait"}
        return bool(used) and all(self.group_of.get(u) == "light" for u in used)

    @staticmethod
    def _addresses_someone(steps, instruction: str = "") -> bool:
        """The behaviour is for a person (the instruction names one), and its first step does not find them."""
        first = steps[0][1].name
        if first in ("turn_to_person", "approach_person", "watch_person", "look_at_person", "listen_and_nod",
                     "let_them_finish", "await_person"):
            return False
        text = " ".join([instruction, *(clause for clause, _, _ in steps)]).lower()
        return bool(re.search(rf"\b(?:{PEOPLE_WORDS})s?\b", unquoted(text)))

    def compose(self, instruction: str, allowed: set[str], name: str, steps=None
                ) -> tuple[str, dict, dict[str, list[str]], dict, list[str]] | None:
        """(source, defaults, choices, pinned values, the plan as procedure lines), or None if no clause names
        a motif. ``steps``: the plan, if already made."""
        steps = self.plan(instruction, allowed) if steps is None else steps
        if not steps:
            return None
        defaults: dict = {}
        choices: dict[str, list[str]] = {}
        pinned: dict = {}
        types: dict[str, str] = {}
        body, lines = [], []
        probed: dict[str, str] = {}  # a branch's condition -> the variable its probe set
        for i, (clause, motif, g) in enumerate(steps, start=1):
            start = len(body)
            keys = {}
            for p in motif.params:
                if p.type == "person" or (motif.group != "motif" and not p.required
                                          and p.name not in ("color", "sound", "text", "pattern", "duration")
                                          and not (g.brightness and p.name == "brightness")
                                          and not (g.pace and p.name in PACED)
                                          and not (_sided(p) and {"left", "right"} & set(g.directions))
                                          and not (g.distances_m and p.unit == "m" and p.name in ("forward", "left"))
                                          and not (g.counts and p.name == "times")):
                    continue  # a skill's optional details stay at their defaults
                key = _fresh(f"{motif.name}_{p.name}", defaults)
                keys[p.name] = key
                defaults[key] = p.default if p.default is not None else _start_value(p)
                types[key] = {"float": "float", "int": "int", "bool": "bool"}.get(p.type, "str")
                if p.choices:
                    choices[key] = list(p.choices)
            args = [f"{p}={k}" for p, k in keys.items()]
            if g.alongside and any(p.name == "wait" for p in motif.params):
                args.append("wait=False")  # it goes on while the next step runs
            call = f"{motif.name}({', '.join(args)})"
            step_defaults = {k: defaults[k] for k in keys.values()}
            fixed, narrowed, _ = bind(g, ast.parse(call), step_defaults, {k: choices[k] for k in keys.values()
                                                                          if k in choices}, SOUNDS)
            params = {keys[p.name]: p for p in motif.params if p.name in keys}
            if "times" in keys and not EACH.search(clause) and [n for _, n in g.counts] != [1]:
                # (of one nod or one flash, the time is that one's: "one slow nod, a good second and a half")
                # a stated time is how long a repeated motif goes on, not each repeat's length ("one second apart" is)
                fixed = {k: v for k, v in fixed.items() if params.get(k) is None or params[k].name not in _CYCLE_TIMES}
            fixed = {k: v for k, v in fixed.items() if _in_range(params.get(k), v)}  # no value the motif refuses
            fixed.update(_speed_from_time(motif, g, keys, fixed, step_defaults))  # a stated time before "slow"
            if TAKES.search(clause):  # "one slow bow that takes about three seconds": all of it, down, held and up
                fixed.update(_whole_time(motif, g, keys, fixed, step_defaults))
            fixed.update(_paced(motif, g, keys, fixed, step_defaults))
            for p in motif.params:  # "no faster than 20 centimetres a second": the base's speed said outright
                if g.speeds_mps and p.name == "speed" and p.unit == "m/s" and "speed" in keys:
                    fixed[keys["speed"]] = round(min(p.max or 9.0, max(p.min or 0.0, g.speeds_mps[0])), 3)
            fixed.update(_amounts(motif, g, keys, fixed, step_defaults))
            fixed.update(_toward(motif, g, keys, fixed, step_defaults))
            fixed.update(_distance_from_time(motif, g, keys, fixed, step_defaults))
            fixed.update(_angle_from_time(motif, g, keys, fixed, step_defaults))
            fixed.update(_count_from_duration(motif, g, keys, fixed, {**step_defaults, **fixed}))
            fixed = {k: v for k, v in fixed.items() if _in_range(params.get(k), v)}
            pinned.update(fixed)
            choices.update(narrowed)
            text = re.sub(r'["\\]', "'", clause)
            if g.only_if_near_m:  # it runs only if someone comes near: wait for them, and end here if nobody does
                near_key, wait_key = _fresh("near_m", defaults), _fresh("near_wait_s", defaults)
                defaults[near_key] = pinned[near_key] = float(g.only_if_near_m)
                defaults[wait_key] = pinned[wait_key] = NEAR_WAIT_S
                types[near_key] = types[wait_key] = "float"
                body += [f"    # only if someone comes within {g.only_if_near_m:g} m",
                         f"    someone = wait_for_person(max_distance={near_key}, timeout={wait_key})",
                         "    if someone is None:", "        return"]
                lines.append(f"{i}. Only if someone comes within {g.only_if_near_m:g} m (`wait_for_person`).")
            body.append(f"    # {i}. {text}")
            counted = any(p.name in ("times", "turns") for p in motif.params)
            times = next((p for p in motif.params if p.name == "times"), None)
            stated = [n for _, n in g.counts]
            if times is not None and "times" in keys and len(stated) == 1 and times.max is not None \
                    and stated[0] > times.max and stated[0] <= 100:
                # "beep a dozen times" with a motif that beeps at most ten: one at a time, that many times over
                defaults[keys["times"]] = pinned[keys["times"]] = 1
                counted = False
            if g.counts and not counted:  # "play the alert sound three times": the call, repeated
                key = _fresh(f"{motif.name}_repeats", defaults)
                defaults[key] = pinned[key] = int(g.counts[0][1])
                types[key] = "int"
                body += [f"    for i in range({key}):", f"        {call}"]
            else:
                body.append(f"    {call}")
            nxt = steps[i][1] if i < len(steps) else None
            if not motif.blocking and motif.group == "light" and (nxt is None or self._light_only(nxt)):
                # "green, then yellow, then red": each colour shows for a while before the next one (and the last
                # one before the behaviour ends)
                key = _fresh(f"{motif.name}_hold_s", defaults)
                shown = fixed.get(keys.get("duration", ""), 0.0) or (1.0 if nxt is not None else 1.5)
                defaults[key] = pinned[key] = float(shown)
                types[key] = "float"
                body.append(f"    wait(seconds={key})")
            lines.append(f"{i}. {clause} (`{motif.name}`).")
            if g.when:  # "if somebody is, beep": the step's lines run under its branch
                body[start:] = self._branch(g.when, steps[i - 2][2].when if i > 1 else "", probed, defaults, pinned,
                                            types, lines) + ["    " + line for line in body[start:]]
        defaults.update(pinned)
        if TALKING.search(unquoted(instruction)) and not URGENT.search(instruction) and "let_them_finish" in allowed and all(
                m.name != "let_them_finish" for _, m, _ in steps):
            # the person is talking: whatever the robot does, it does not talk over them
            body[:0] = ["    # 0. let the person finish talking first", "    let_them_finish()"]
            lines.insert(0, "0. Let the person finish talking (`let_them_finish`).")
        situation = " ".join(c for c, acting in clauses(instruction) if not acting)
        if steps[0][2].when:  # the first step waits on what the scene shows: its probe is all the waiting there is
            return self._source(name, instruction, defaults, types, body), defaults, choices, pinned, lines
        someone = (self._addresses_someone(steps, instruction) or (
            ARRIVING.search(unquoted(situation)) is not None and steps[0][1].name in ("watch_person", "look_at_person"))
        ) and not steps[0][2].still and not steps[0][2].only_if_near_m  # a first step done without moving: not even to
        # face them; one that waits for someone to come near: the wait is its own
        if steps[0][2].still:
            pass  # a first step done without moving ("don't react to it"): no waiting on them, no facing them
        elif LEAVING_NOW.search(unquoted(situation)) and "wait_until_leaving" in allowed and all(
                m.name != "wait_until_leaving" for _, m, _ in steps) and steps[0][1].name not in (
                "follow_person", "watch_person", "look_at_person"):
            # "your colleague walks off: call out 'see you tomorrow'", "... flash white twice as a goodbye": said or
            # shown to them as they go, once they set off (a step that tracks them needs no wait)
            body[:0] = ["    # 0. watch the person until they set off", "    wait_until_leaving()"]
            lines.insert(0, "0. Wait until the person sets off (`wait_until_leaving`).")
        elif (WAVES_AT_YOU.search(unquoted(instruction)) or WAVE_SEEN.search(unquoted(situation))) and \
                "wait_for_wave" in allowed and steps[0][1].name not in (
                "wait_for_wave", "await_person"):
            # they wave at the robot: it answers the wave once it is made, watching them until then
            # (facing them turns the base: not when told to stay put, the wait looks at them already)
            first = ["    turn_to_person()"] if someone and "turn_to_person" in allowed and not \
                {TRAVEL, "base"} & set(ground(instruction, self.robot).prohibited) else []
            # "don't move a thing before the cue": the wait for the wave is made without moving, not even to look
            frozen = STILL_BEFORE.search(unquoted(instruction)) is not None and any(
                p.name == "still" for p in self._motif("wait_for_wave").params)
            body[:0] = ["    # 0. watch the person until they wave, then face them",
                        "    wait_for_wave(still=True)" if frozen else "    wait_for_wave()", *([] if frozen else first)]
            lines.insert(0, "0. Wait for the person's wave and face them (`wait_for_wave`).")
        elif someone and WHILE_THEY.search(steps[0][0]) and self._light_only(steps[0][1]):
            pass  # "show a yellow light while they're crossing": lit at once, kept on while they do it
        elif someone and PASSING_BY.search(unquoted(situation)) and self._travels(steps[0][1]):
            pass  # "someone is about to cross in front of you: back up": making room comes first, not waiting for them
        elif someone and CALLED_OVER.search(unquoted(situation)) and "turn_to_person" in allowed and not {
                TRAVEL, "base"} & set(ground(instruction, self.robot).prohibited):
            # someone who calls the robot over waits where they are: no waiting for them to come near; face them
            body[:0] = ["    # 0. face the person who called", "    turn_to_person()"]
            lines.insert(0, "0. Face the person (`turn_to_person`).")
        elif someone and TALKING.search(unquoted(situation)) and not ARRIVING.search(unquoted(situation)) and \
                "turn_to_person" in allowed and not {
                TRAVEL, "base"} & set(ground(instruction, self.robot).prohibited) and steps[0][1].name != "let_them_finish":
            # someone talking to the robot is there already: face them, no waiting for them to come near
            body[:0] = ["    # 0. face the person", "    turn_to_person()"]
            lines.insert(0, "0. Face the person (`turn_to_person`).")
        elif someone and "await_person" in allowed and not TALKING.search(unquoted(situation)):
            # acting towards a person: wait until they are near and as close as they will come, and face them
            body[:0] = ["    # 0. wait until the person is near and as close as they will come, then face them",
                        "    await_person()"]
            lines.insert(0, "0. Wait for the person to come near and face them (`await_person`).")
        elif someone and "turn_to_person" in allowed:
            body[:0] = ["    # 0. wait until the person is near, then face them",
                        "    wait_for_person(max_distance=3.0, timeout=10.0)", "    turn_to_person()"]
            lines.insert(0, "0. Wait for the person to come near and face them (`wait_for_person`, "
                            "`turn_to_person`).")
        elif someone and any(s.name == "wait_for_person" for s in self.robot.skills):
            # (told to keep still: no turning to them, but still waiting for them to come near)
            body[:0] = ["    # 0. wait until the person is near", "    wait_for_person(max_distance=2.5, timeout=10.0)"]
            lines.insert(0, "0. Wait for the person to come near (`wait_for_person`).")
        return self._source(name, instruction, defaults, types, body), defaults, choices, pinned, lines

    @staticmethod
    def _source(name: str, instruction: str, defaults: dict, types: dict[str, str], body: list[str]) -> str:
        signature = ", ".join(f"{k}: {types[k]} = {v!r}" for k, v in defaults.items())
        doc = re.sub(r'["\\]', "'", instruction.strip().splitlines()[0])[:150]
        return "\n".join([f"def {name}({signature}):", f'    """{doc}"""', *body, ""])

    @staticmethod
    def _branch(when: str, before: str, probed: dict[str, str], defaults: dict, pinned: dict,
                types: dict[str, str], lines: list[str]) -> list[str]:
        """The lines that open a step's branch: none if the step before is in it too; ``else:`` after the other
        branch of the same condition; else the probe (once per condition) and ``if``."""
        if when == before:
            return []
        kind = when.lstrip("!")
        if before and before.lstrip("!") == kind:
            lines.insert(len(lines) - 1, f"Otherwise ({when}):")
            return ["    else:"]
        out = []
        if kind not in probed:
            var, (probe, arg, value, extra) = f"someone_{kind}", BRANCH_PROBES[kind]
            key = _fresh(f"{probe}_{arg}", defaults)
            defaults[key] = pinned[key] = value
            types[key] = "float"
            out = [f"    # is {BRANCH_WORDS[kind]}?", f"    {var} = {probe}({arg}={key}{extra})"]
            probed[kind] = var
        lines.insert(len(lines) - 1, f"If {'not ' if when.startswith('!') else ''}{BRANCH_WORDS[kind]} (`{BRANCH_PROBES[kind][0]}`):")
        return out + [f"    if {'not ' if when.startswith('!') else ''}{probed[kind]}:"]


# the answer a sentence gives after "answer ...": "you didn't", "no, not yet" / "you did", "yes"
ANSWER_NO = re.compile(r"^(?:that\s+)?(?:no\b|nope\b|not\s+(?:yet|really|at\s+all)\b|(?:you|it|they|that)\s+(?:didn't|did\s+not|don't|"
                       r"doesn't|does\s+not|do\s+not|haven't|have\s+not|can't|cannot|won't|aren't|isn't|weren't)\b)")
ANSWER_YES = re.compile(r"^(?:that\s+)?(?:yes\b|yeah\b|yep\b|you\s+(?:did|do|have|can|will|are|were)(?:\s+(?:get|understand|follow)\w*)?"
                        r"(?:\s+it)?\s*$)")
# "at most 1 m", "about 90 degrees", "for 2 s": only an amount, of the step before
AMOUNT_ONLY = re.compile(r"(?:and\s+)?(?:for\s+)?(?:at\s+most|no\s+more\s+than|up\s+to|about|around|roughly|exactly|just|only)?\s*"
                         r"(?:\d+(?:\.\d+)?|a|an|one|two|three|half\s+a)\s*(?:m|cm|metres?|meters?|centimetres?|centimeters?|"
                         r"degrees?|°|s|secs?|seconds?)")
# "500 ms on", "half a second off": how long each flash is lit, or dark between
ON_OFF = re.compile(r"(?:and\s+)?(?:(?:about|around|roughly)\s+)?(?:\d+(?:\.\d+)?|half\s+a|a|one|two)\s*(?:ms|msec|milliseconds?|s|secs?|"
                    r"seconds?)\s+(?P<which>on|off|dark|lit)(?:\s+(?:each(?:\s+time)?|every\s+time|in\s+between|between))?")
# "just the once, and hold it at the bottom for a second": how long the step before holds (and that it is one)
HOLD_IT = re.compile(r"(?:(?P<once>(?:just|only)\s+(?:the\s+)?once|once\s+only|a\s+single\s+time)\s*,?\s*)?(?:and\s+)?(?:then\s+)?"
                     r"(?:hold|keep|stay)\s+(?:it|that|this|there|the\s+(?:pose|bow|position|nod|look|paw|leg))\b(?!\s+still)")
# "before you straighten up", "then come back up": a step's own way back, for a step that comes back of itself
RISE_AGAIN = re.compile(r"(?:and\s+)?(?:then\s+|before\s+|until\s+)?(?:you\s+)?(?:straighten(?:\s+(?:up|back\s+up))?|"
                        r"stand\s+(?:back\s+)?up(?:\s+straight)?|come\s+(?:back\s+)?up|rise(?:\s+again)?|get\s+back\s+up|"
                        r"lift\s+(?:your\s+)?head\s+(?:back\s+)?up)(?:\s+again)?")
# "then drop back to your normal height", "go back to how you were": what a pose held for a time does by itself
BACK_TO_NORMAL = re.compile(r"(?:and\s+|then\s+)*(?:drop|come|go|get|settle|sink|return|lower\s+yourself|relax)\s+(?:back\s+)?"
                            r"(?:down\s+)?(?:to\s+)?(?:your\s+)?(?:normal|usual|regular|ordinary|standing|original|resting)\s+"
                            r"(?:height|pose|position|self|stance|posture|level)(?:\s+again)?|(?:and\s+|then\s+)*(?:relax|"
                            r"go\s+back\s+to\s+(?:normal|how\s+you\s+were))(?:\s+again)?", re.IGNORECASE)
RISES = re.compile(r"\b(?:rises|and\s+rises|then\s+stands?\s+again|straightens|comes\s+back\s+up|back\s+up)\b")
# "alternate a yellow flash and a beep, three of each": two steps taking turns
ALTERNATE = re.compile(r"^(?:and\s+|then\s+)*alternat(?:e|ing)\s+(?:between\s+)?(?P<a>[^,]+?)\s+(?:and|with)\s+(?P<b>[^,]+?)"
                       r"(?P<rest>(?:,|\s+(?:\d+|one|two|three|four|five|six|twice|once|starting|beginning)\b).*)?$", re.IGNORECASE)
# ", beeping once at the end of each spin", ", chiming after every turn": a step done after each repeat of the one before
GERUND_EACH = re.compile(r",\s*(?:and\s+)?(?P<ger>[a-z]{3,}ing)\b(?P<rest>[^,]*?\b(?:(?:at\s+the\s+end\s+of|after|with|on|at|"
                         r"following)\s+(?:each|every)\s+\w+|(?:each|every)\s+time\s+you\s+(?:reach|get\s+to|arrive\s+at|come\s+to)"
                         r"\s+(?:a|the|each|one)\s+\w+))\s*$", re.IGNORECASE)
# "(if you use your light at all, keep it dim: a third of full brightness at most)": how, if at all
IF_AT_ALL = re.compile(r"\s*\(\s*if\s+you\s+(?:use|show|turn\s+on|switch\s+on|light)\s+(?:your|the|a|any)?\s*\w+(?:\s+\w+)?\s+at\s+all\b"
                       r"[^)]*\)|(?:^|(?<=[.;!?]))\s*if\s+you\s+(?:use|show|turn\s+on|switch\s+on)\s+(?:your|the|a|any)?\s*\w+"
                       r"(?:\s+\w+)?\s+at\s+all\b[^.;!?]*[.;!?]?", re.IGNORECASE)
# "beeping once when you're halfway round", "chime when you're halfway there": in the middle of the step before
HALFWAY = re.compile(r"(?:and\s+)?(?P<act>.+?)\s+(?:when|once|as\s+soon\s+as|as)\s+you(?:'re|\s+are|'ve|\s+have)?\s+(?:got\s+|gone\s+|come\s+)?"
                     r"(?:halfway|half\s*-?\s*way)(?:\s+(?:round|around|there|through|across|along))?$")
# "beep as you set off", "play the happy sound just as you begin": at the start of the step before
AS_YOU_START = re.compile(r"(?:and\s+)?(?:then\s+)?(?P<act>.+?)\s+(?:just\s+|right\s+)?(?:as|when|the\s+moment|once)\s+you\s+"
                          r"(?:set\s+off|start(?:\s+off|\s+moving|\s+turning|\s+out)?|begin|get\s+going|move\s+off|pull\s+away)$")
# "only when you've finished saying it", "once you're done speaking": after the robot's own words, as steps follow
OWN_WORDS_DONE = re.compile(r"(?:and\s+)?(?:then\s+)?(?:only\s+)?(?:when|once|after|as\s+soon\s+as)\s+you(?:'ve|\s+have|'re|\s+are)?\s+"
                            r"(?:finished|done|stopped|through)\s+(?:with\s+)?(?:saying|speaking|talking|the\s+words)(?:\s+(?:it|that|them))?")
# "... back to where you started": where the robot began
WHERE_STARTED = re.compile(r"\bback\s+(?:again\s+)?to\s+(?:where\s+you\s+(?:started|were|began|set\s+off)|your\s+(?:starting|start|"
                           r"original|first)\s+(?:spot|place|point|position))\b", re.IGNORECASE)
# "keep a light on", "switch your lights on": lit (in no colour said)
LIGHT_ON = re.compile(r"\b(?:(?:keep|leave|have|switch|turn|put|get)\s+(?:a|the|your|some)\s+(?:\w+\s+)?lights?\s+on|"
                      r"(?:keep|leave|have)\s+(?:a|the|your|some)\s+(?:\w+\s+)?lights?\s+(?:shining|lit|glowing|burning|going)|"
                      r"with\s+(?:a|the|your)\s+(?:\w+\s+)?lights?\s+(?:on|shining|lit|glowing)|"
                      r"(?:switch|turn|put)\s+on\s+(?:a|the|your|some)\s+(?:\w+\s+)?lights?)\b", re.IGNORECASE)
# "keep your light orange for just as long as it lasts": lit for the length of the step it goes with, no longer
AS_LONG_AS_IT = re.compile(r"\bfor\s+(?:just\s+|exactly\s+|precisely\s+)?(?:as\s+long\s+as|the\s+(?:length|duration)\s+of)\s+"
                           r"(?:it|that|this|the\s+(?:sound|noise|tune|jingle|chime|beep|words?|sentence|nod|move|turn))"
                           r"(?:\s+(?:lasts|plays|goes\s+on|is\s+playing|runs|takes))?\b", re.IGNORECASE)
# "All at the same moment: ...", "Do these together: ...": the steps listed after the colon start together
ALL_AT_ONCE = re.compile(r"(?:^|[.;!?]\s+)[^.;!?:]*\b(?:at\s+the\s+(?:same|very\s+same)\s+(?:time|moment|instant)|all\s+at\s+once|"
                         r"together|simultaneously)\s*:\s*(?P<rest>[^.;!?]+)", re.IGNORECASE)
# "beep at the same moment", "... simultaneously": at once with the step before
SAME_MOMENT = re.compile(r",?\s+(?:at\s+the\s+(?:same|very\s+same)\s+(?:time|moment|instant)|simultaneously|in\s+the\s+same\s+"
                         r"moment)\s*$", re.IGNORECASE)
# "... and back to the front three times": a look's own way back (and how often the look is made)
LOOK_BACK = re.compile(r"(?:and\s+)?(?:then\s+)?(?:look\s+|turn\s+|come\s+|glance\s+)?back(?:\s+to\s+(?:the\s+)?(?:front|centre|"
                       r"center|middle|ahead)|\s+ahead|\s+again)*(?:,?\s+(?P<n>(?:\d+|two|three|four|five|six|seven|eight|"
                       r"nine|ten)\s+times|twice|thrice))?(?:\s+(?:in\s+all|over|in\s+a\s+row))?", re.IGNORECASE)
RETURNS = re.compile(r"\b(?:and\s+back|then\s+back|back\s+ahead|and\s+level\s+again|comes?\s+back)\b", re.IGNORECASE)
# "slowly enough that it takes about ten seconds", "taking about three seconds": how long the step before takes
TAKES_ONLY = re.compile(r"(?:and\s+)?(?:(?:\w+ly|slow|fast)\s+)?(?:enough\s+)?(?:so\s+)?(?:that\s+)?(?:it\s+|the\s+whole\s+thing\s+|"
                        r"the\s+(?:turn|circle|spin|move|drive)\s+)?(?:takes?|taking|lasts?|lasting|over)\s+(?:about\s+|around\s+|"
                        r"roughly\s+|some\s+|just\s+|a\s+good\s+)?[\w.]+\s+(?:seconds?|secs?|s|minutes?)(?:\s+(?:in\s+all|altogether|"
                        r"in\s+total|or\s+so))?", re.IGNORECASE)
STOP_S = 0.5  # s: "drive forward one metre, stop, and beep": the stop is a moment's pause, not a wait
# "then stop": a motion's end
STOP_ONLY = re.compile(r"(?:and\s+|then\s+)*(?:stop|halt|come\s+to\s+a\s+(?:stop|halt)|stop\s+there|stop\s+turning|"
                       r"stop\s+moving)", re.IGNORECASE)
# "... while you drive one metre forward": a step that goes somewhere (said before it is planned)
TRAVEL_WORDS = r"\b(?:drive|drives|driving|walk|walks|walking|roll|rolling|move|moving|go|going|travel|head|back\s+up|" \
               r"reverse|reversing|trot|trotting|cross|crossing|forwards?|backwards?)\b"
# "nod twice at the same time as you say it", "... while you do it": at once with the step before
AS_YOU_DO_IT = re.compile(r",?\s+(?:at\s+the\s+same\s+time\s+as|while|as|whilst)\s+you\s+(?:say|speak|do|play|sing|make)\s+"
                          r"(?:it|that|this|them|those\s+words|the\s+words)\s*$")
# "twice that distance", "half as long this time", "three times as far": a value measured against an earlier step's
RELATIVE = re.compile(r"\b(?P<f>twice|double|three\s+times|half)\s+(?:as\s+(?P<as>far|long|much|wide)(?:\s+again)?(?:\s+as\s+"
                      r"(?:before|that|the\s+first(?:\s+one)?|last\s+time))?|(?:that|the|this)\s+(?P<what>distance|time|length|"
                      r"amount|angle|far|long)(?:\s+again)?)", re.IGNORECASE)
RELATIVE_FACTORS = {"twice": 2.0, "double": 2.0, "three times": 3.0, "half": 0.5}
# "then make it brighter for another two", "go dimmer": the light again at another level
BRIGHTER = re.compile(r"(?:(?:then|and)\s+)*(?:(?:make|turn|set)\s+(?:it|that|the\s+light|your\s+light|them)\s+|go\s+|get\s+|glow\s+|"
                      r"shine\s+)?(?:a\s+(?:bit|little|lot)\s+|much\s+)?(?P<way>brighter|dimmer)(?:\s+.*)?")
# "and let the light go out with the last nod": the light off after the step before
LIGHT_OUT = re.compile(r"(?:and\s+)?(?:then\s+)?(?:let|have|make)\s+(?:the|your|its)\s+(?:lights?|leds?|glow)\s+(?:go\s+out|go\s+off|"
                       r"go\s+dark|fade(?:\s+out|\s+away)?|switch\s+off|die(?:\s+away)?)(?:\s+(?:with|after|at|on)\s+.+)?")
# "go dark for a second", "lights off for 2 s": dark, and that long
GO_DARK = re.compile(r"(?:(?:then|and)\s+)*(?:go|stay|turn|switch|be)\s+(?:dark|off)(?:\s+(?:again|briefly))?(?:\s+for\s+.+)?|"
                     r"(?:(?:then|and)\s+)*(?:(?:your|the)\s+)?lights?\s+(?:off|out)\s+for\s+.+")
# "then go on for twice that distance": the same step, further
GO_ON = re.compile(r"(?:go\s+on|keep\s+going|carry\s+on|continue|do\s+it|do\s+that|go|the\s+same)")
# "(about two seconds in each pose)": every step is held that long
IN_EACH_POSE = re.compile(r"\b(?:for\s+)?(?:about\s+|around\s+|roughly\s+|some\s+)?(?:\d+(?:\.\d+)?|a|one|two|three|four|five|half\s+a)\s+"
                          r"(?:seconds?|secs?|s)\s+(?:in|for|on|at|of)\s+(?:each|every)\s+(?:pose|position|posture|one|step)\b",
                          re.IGNORECASE)
# "hold each pose for 2 s", "keep each look for a second": every step before it that has a time of its own
HOLD_EACH = re.compile(r"(?:and\s+)?(?:(?:hold|keep|stay\s+in|pause\s+in|remain\s+in)\s+(?:each|every)\s+(?:one|pose|position|look|"
                       r"step|of\s+them|glance|direction|level|colou?r|brightness)\b|(?:for\s+)?(?:about\s+|around\s+|roughly\s+|"
                       r"some\s+|just\s+)?(?:a|an|one|two|three|four|five|half\s+a|\d+(?:\.\d+)?)\s+(?:\w+\s+)?(?:seconds?|secs?|s)\s+"
                       r"(?:at|in|on|for)\s+(?:each|every)\s+(?:one|pose|position|look|step|level|colou?r|brightness|stage))")
# "then speed up for the next metre", "slow down for the last half metre": the step before, again, at that pace
PACE_CHANGE = re.compile(r"(?:and\s+|then\s+)*(?:speed\s+up|go\s+faster|accelerate|slow\s+down|go\s+slower|decelerate)\b")
# "then mirror it", "mirror the whole thing": every step so far again, left and right swapped
MIRROR_ALL = re.compile(r"(?:and\s+|then\s+)*mirror\s+(?:it|that|this|them|the\s+whole\s+thing|everything|all\s+of\s+it)"
                        r"(?:\s+(?:back|afterwards|too))?")
# what a branch's condition asks the scene, and the probe motif that answers it: (motif, argument, value, the rest)
BRANCH_PROBES = {"ahead": ("sees_person", "max_distance", 3.0, ", ahead_only=True"),
                 "there": ("sees_person", "max_distance", 4.0, ""),
                 "waves": ("sees_wave", "timeout", 10.0, "")}
BRANCH_WORDS = {"ahead": "someone in front", "there": "someone near", "waves": "someone waving"}

# "finally turn to face the front again", "look straight ahead again"
FACE_FRONT = re.compile(r"(?:and\s+)?(?:(?:(?:turn|come)\s+(?:back\s+)?(?:round\s+)?to\s+|(?:end|finish)(?:\s+up)?\s+|"
                        r"ending\s+(?:up\s+)?|go\s+back\s+to\s+)?(?:face|facing|look|looking)\s+(?:the\s+)?"
                        r"(?:front|forwards?|straight\s+ahead|ahead)(?:\s+again)?\b|"
                        # "come back to the centre" (after looks to the sides): the gaze, back to the middle
                        r"(?:(?:come|go|get|turn|look)\s+back\s+|return\s+|back\s+)to\s+(?:the\s+)?(?:centre|center|middle)\b|"
                        r"re-?cent(?:re|er)\b|eyes\s+(?:front|forward|ahead)\b)")
# "back up the whole way to where you started"
WHOLE_WAY = re.compile(r"\b(?:the\s+whole\s+way|all\s+the\s+way|to\s+where\s+you\s+(?:started|began|were)|back\s+to\s+the\s+start)\b")
# the situation says the person goes by ("someone is about to cross in front of you"): they will not come up and stop
PASSING_BY = re.compile(r"\b(?:cross(?:es|ing)?|walk(?:s|ing)?\s+(?:past|by)|pass(?:es|ing)?\s+(?:by|in\s+front)|"
                        r"go(?:es|ing)?\s+(?:past|by)|(?:hurr(?:y|ies|ying)|dash(?:es|ing)?|rush(?:es|ing)?|run(?:s|ning)?|"
                        r"rac(?:e|es|ing)|jog(?:s|ging)?|stroll(?:s|ing)?)\s+(?:past|by))\b", re.IGNORECASE)
# "don't move a thing before the cue", "stay completely still until they wave": no motion at all until then
STILL_BEFORE = re.compile(r"\b(?:(?:don't|do\s+not|never)\s+(?:move|budge|stir)(?:\s+(?:a\s+(?:thing|muscle|bit)|at\s+all))?|"
                          r"(?:stay|keep|remain|be)\s+(?:perfectly\s+|completely\s+|totally\s+)?(?:still|motionless|frozen))\s+"
                          r"(?:before|until|till)\b", re.IGNORECASE)
# "while they're crossing", "the whole time they're talking": a step kept up during what the person does
WHILE_THEY = re.compile(r"(?:\b(?:while|whilst|as\s+long\s+as|the\s+whole\s+time|all\s+the\s+time|for\s+as\s+long\s+as)|,)\s+(?:they|he|she)"
                        r"(?:'re|\s+are|'s|\s+is|\s+keep|\s+keeps)?\s+(?:still\s+)?(?P<verb>[a-z]+)", re.IGNORECASE)
# "... while you turn", "while you're moving": the move under way, said again
MOVING_ALONG = re.compile(r"(?:you(?:'re|\s+are)?\s+)?(?:still\s+)?(?:turn|turning|spin|spinning|rotate|rotating|drive|driving|move|"
                          r"moving|go|going|roll|rolling|walk|walking|travel|travelling|reverse|reversing|back\s+up|"
                          r"backing\s+up|do\s+it|doing\s+it)(?:\s+(?:round|around|along|over|it))?", re.IGNORECASE)
# "once you're past him", "when you've got past her": a step after getting past, which the instruction takes as done
ONCE_PAST = re.compile(r"\b(?:once|when|after|as\s+soon\s+as)\s+you(?:'re|\s+are|'ve|\s+have)\s+(?:got(?:ten)?\s+|gone\s+|"
                       r"made\s+it\s+|squeezed\s+|slipped\s+)?(?:past|by|through)\b", re.IGNORECASE)
# "get out of their way by moving a metre to your left", "greet them by nodding twice": how it is done is the step
BY_DOING = re.compile(r"(?<=\w)\s+by\s+(?P<ger>(?!(?:nothing|something|anything|everything|morning|evening|being)\b)"
                      r"[a-z]{2,}ing)\b(?P<rest>.*)$", re.IGNORECASE)
# "stopping halfway for two seconds", "pause for a moment half way": a stop part of the way, for a while
STOP_PART_WAY = re.compile(r"\b(?:stop|stopping|pause|pausing|wait|waiting|halt|halting)\s+(?:for\s+[^,;]*?\s+)?"
                           r"(?:halfway|half\s*-?\s*way|part\s*-?\s*way|in\s+the\s+middle|midway)\b", re.IGNORECASE)
ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7, "eighth": 8,
            "ninth": 9, "tenth": 10}
# "shake your head while the confused sound plays": the sound named, started with the step
SOUND_PLAYS = re.compile(r"(?:,|\bwhile|\bas|\bwhilst)\s+(?:the|a|your)\s+(?P<s>beep|chime|happy|sad|confused|alert)"
                         r"(?:\s+(?:sound|tune|noise|one|jingle))?\s+(?:plays|is\s+playing|sounds|goes|rings)\b", re.IGNORECASE)
# ", sounding the alert twice while you're turning", ", saying 'Coming through' twice on the way": signals along a move
SIGNAL_ALONG = re.compile(r",\s*(?:and\s+)?(?:while\s+)?(?:sounding|beeping|chiming|playing|saying|calling\s+out|announcing|"
                          r"shouting|singing)\b", re.IGNORECASE)
# motifs placed by a rule of this module alone, never ranked by their words
RULE_ONLY = frozenset({"keep_eyes_off"})
# "look away until they've finished", "until she has gone by": the look lasts as long as what they do
UNTIL_THEY = re.compile(r"\b(?:until|till)\s+(?:they|he|she)(?:'ve|\s+have|'re|\s+are|'s|\s+has|\s+is)?\s+(?:\w+ly\s+)?"
                        r"(?P<verb>[a-z]+)(?:\s+(?:by|past))?", re.IGNORECASE)
# "no faster than 20 centimetres a second", "at most 0.3 m/s": a cap on the step before's speed
SPEED_CAP = re.compile(r"(?:and\s+)?(?:no|not|never)\s+(?:faster|quicker|more)\s+than|(?:and\s+)?(?:at|under|below|at\s+most|up\s+to|"
                       r"max(?:imum)?)\b")
# "with a single beep right when the colour changes": that step between the two colours
AT_THE_CHANGE = re.compile(r",?\s*(?:and\s+)?with\s+(?P<what>(?:a|an|one)\s+(?:single\s+|short\s+|quick\s+|little\s+)?\w+)\s+"
                           r"(?:right\s+|just\s+|exactly\s+)?(?:when|as|at\s+the\s+moment)\s+(?:the\s+|your\s+)?(?:colou?rs?|lights?)\s+"
                           r"(?:changes?|switch(?:es)?)\b", re.IGNORECASE)
# "and then blue for four": a number with the unit of the time before it
ELIDED_DISTANCE = re.compile(r"\b(?:another|a\s+further|a\s+last|the\s+last|a\s+final|one\s+more)\s+(\d+(?:\.\d+)?)\b"
                             r"(?!\s*(?:%|percent|degrees?|deg|seconds?|secs?|s\b|times?|minutes?))")
ELIDED_TIME = re.compile(r"\b(?:for|another)\s+(\d+(?:\.\d+)?|one|two|three|four|five|six|seven|eight|nine|ten)\s*(?:more\s*)?$")
COUNT_TO = re.compile(r"\bcount\s+(?:out\s+loud\s+|aloud\s+|up\s+|out\s+)*(?:from\s+(?:one|1)\s+)?to\s+(two|three|four|five|six|"
                      r"seven|eight|nine|ten|\d+)\b")
# "someone calls you over", "beckons you": they wait where they are for the robot to come
CALLED_OVER = re.compile(r"\b(?:calls?|calling|waves?|waving|beckons?|beckoning|gestures?|motions?)\s+(?:you|to\s+you)\s+(?:over|across)\b|"
                         r"\bbeckons?\b|\basks?\s+you\s+to\s+come\b", re.IGNORECASE)
# the instruction says not to wait ("excuse yourself straight away"): no waiting for the speaker to finish first
URGENT = re.compile(r"\b(?:straight\s+away|right\s+away|immediately|at\s+once|urgent(?:ly)?|right\s+now|"
                    r"without\s+waiting|interrupt(?:ing)?\s+(?:them|him|her))\b", re.IGNORECASE)


def _without_reported(clause: str, instead: str = "") -> str:
    """The clause up to the words it reports ("tell them to leave the package" -> "tell them to ")."""
    clause = without_manner(clause)
    reported = REPORTED.search(clause)
    return clause[:reported.start("words")] + instead if reported else clause


def quoted_in(clause: str) -> bool:
    """The clause quotes words (said as written, never made fuller)."""
    return bool(re.search(r'"[^"]*"|\u201c[^\u201d]*\u201d|' + SINGLE_QUOTED, clause))


def _spoken_items(motif: Skill, g: Grounding) -> list[str]:
    """The items of a spoken list ("One, two, three!"), when the step says nothing else; else []."""
    if not g.speech or len(g.speech) != 1 or not any(p.name == "text" for p in motif.params):
        return []
    items = [w.strip(" !.?") for w in g.speech[0].split(",")]
    return items if len(items) > 1 and all(w and len(w.split()) <= 2 for w in items) else []


def _speaks(m: Skill) -> bool:
    return any(p.name == "text" for p in m.params)


def _companion_split(clause: str) -> list[str]:
    """"turn 120 degrees in two steps, with a chime after each step": the turn, and the chime after each."""
    tail = COMPANION_TAIL.search(clause)
    if tail and tail.start() > 0:
        return [clause[:tail.start()], tail.group("tail")]
    gerund = GERUND_EACH.search(clause)
    if gerund and gerund.start() > 0:  # "spin round twice, beeping once at the end of each spin": the beep after each
        return [clause[:gerund.start()], _from_gerund(gerund.group("ger").lower()) + gerund.group("rest")]
    ending = re.search(r"\s+and\s+(?=(?:end|finish)\s+(?:up\s+)?facing\b)", clause, re.IGNORECASE)  # "... and finish facing it"
    return [clause[:ending.start()], clause[ending.end():]] if ending else [clause]


def summary(m: Skill) -> str:
    """What a motif is, in a line: its name and its docstring's first line."""
    first = (m.doc or "").strip().splitlines()[0] if (m.doc or "").strip() else ""
    return f"{m.name.replace('_', ' ')}: {first}"


def _count_from_duration(motif: Skill, g: Grounding, keys: dict[str, str], fixed: dict, defaults: dict) -> dict:
    """"Blink red for three seconds": a repeated motif with no duration of its own repeats for the stated time,
    its cycle being the sum of its per-repeat times (``on_s`` + ``off_s``)."""
    names = {p.name for p in motif.params}
    if "times" not in keys or keys["times"] in fixed or g.counts or len(g.durations_s) != 1 \
            or names & {"seconds", "duration"}:
        return {}
    cycle = sum(float(defaults[keys[n]]) for n in ("on_s", "off_s", "period_s", "gap_s") if n in keys)
    if "on_s" in keys and "off_s" not in keys and "gap_s" not in keys:
        cycle *= 2  # on for on_s, off as long
    if cycle <= 0:
        return {}
    times = next(p for p in motif.params if p.name == "times")
    n = max(1, round(g.durations_s[0] / cycle))
    return {keys["times"]: min(n, int(times.max)) if times.max is not None else n}


# the people an instruction can name: pronouns and everyday roles ("a delivery driver", "the nurse", "grandma")
PEOPLE_WORDS = (r"them|him|her|person|someone|somebody|everyone|visitor|child|children|they|man|woman|guest|people|"
                r"anyone|anybody|kids?|customer|friend|stranger|user|lady|gentleman|boy|girl|driver|courier|shopper|"
                r"pupil|student|teacher|nurse|doctor|patient|receptionist|colleague|coworker|boss|manager|neighbou?r|"
                r"grandma|grandpa|granny|mum|mom|dad|parent|baby|toddler|client|passer-?by|passenger|cleaner|guard|"
                r"postman|postwoman|waiter|waitress|chef|cook|owner|tourist|traveller|traveler|"
                r"volunteer|worker|staff|employee|resident|partner|husband|wife|son|daughter|sister|brother")
PERSON = re.compile(rf"\b(?:{PEOPLE_WORDS}|me|you're\s+being)s?\b", re.IGNORECASE)
LIGHT_TO = re.compile(rf"(?:and\s+)?(?:turn|make|set|switch|change|light)\s+(?:it|them|(?:the|your)\s+(?:lights?|leds?|"
                      rf"light\s+strip|lamp))(?:\s+(?:to|into))?\s+(?:a\s+)?(?:{'|'.join(COLORS)})(?:\s+(?:again|now|next))?")
_COLOUR_ONLY = re.compile(rf"(?:and\s+)?(?:in\s+|to\s+)?(?:{'|'.join(COLORS)})(?:\s+(?:again|too|next|now))?")
# the words of a prohibition inside a clause ("without a sound", "with your lights kept off"): they say what the
# step must not use, not what it is
CONSTRAINT_WORDS = re.compile(r"\b(?:without|with\s+no)\s+(?:a\s+|any\s+|your\s+|the\s+)?(?:sounds?|noises?|lights?|words?|"
                              r"speaking|talking|a\s+word|saying\s+(?:a\s+(?:single\s+)?word|anything)|making\s+(?:a\s+|any\s+)?(?:sound|noise)s?|lighting\s+up)\b|"
                              r"\bwith\s+(?:your|the|its)\s+lights?\s+(?:kept\s+|switched\s+|turned\s+|still\s+)?off\b|"
                              # ("congratulate her from where you are": staying put is the rule, not the step)
                              r"\bfrom\s+(?:right\s+)?(?:where\s+you\s+(?:are|stand|sit)|your\s+(?:spot|place))\b",
                              re.IGNORECASE)
# "give them five seconds (in case ...)", "allow her a moment": time for someone else, the robot waiting
GIVE_TIME = re.compile(r"(?:and\s+)?(?:give|allow|leave)\s+(?:them|him|her|it|the\s+\w+)\s+(?:\d+(?:\.\d+)?|a|one|two|three|"
                       r"four|five|six|seven|eight|nine|ten|a\s+few|a\s+couple\s+of)\s+(?:more\s+)?(?:seconds?|minutes?|moments?)\b")
# words that, left alone by the clause split, say when or how rather than what ("..., still, with the lights off")
_ADVERBS_ALONE = frozenset({"still", "too", "also", "now", "then", "instead", "anyway", "meanwhile", "throughout",
                            "as well", "again and again", "though", "please", "thanks"})
SAME = re.compile(r"\b(?:(?:the\s+|that\s+|this\s+)?same\s+(?:amount|distance|angle|way|number|length|again|time|duration|"
                  r"turn|move|movement|motion|step|glance|look)|as\s+(?:far|much|long)\s+again|"
                  r"as\s+far|as\s+much)\b", re.IGNORECASE)
_NUMBER_WORDS = {"once": 1, "twice": 2, "thrice": 3, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
                 "seven": 7, "eight": 8, "nine": 9, "ten": 10}


def _times(word: str, more: bool = False) -> int | None:
    """'three' -> 3, '4' -> 4; ``more`` ("twice more"): that many after the first time."""
    n = int(word) if word.isdigit() else _NUMBER_WORDS.get(word.lower())
    return None if n is None else n + 1 if more else n


EACH = re.compile(r"\b(?:apart|between|each|every|per|gaps?|pauses?|intervals?)\b", re.IGNORECASE)
PACED = ("speed", "speed_scale")  # what "slowly" / "quickly" changes, beside the per-repeat times below
_CYCLE_TIMES = ("on_s", "off_s", "gap_s", "period_s", "pause_s")
SLOW_SPEED, FAST_SPEED = 0.45, 0.6  # slow: this far from the minimum towards the default; fast: towards the maximum
SLOW_TIME, FAST_TIME = 1.6, 0.6  # per-repeat times, stretched or shortened


def _paced(motif: Skill, g: Grounding, keys: dict[str, str], fixed: dict, defaults: dict) -> dict:
    """"Nod slowly", "a quick glance": the step's speeds and per-repeat times move from their defaults, within
    the motif's ranges; a value the instruction states stays as stated."""
    if g.pace not in ("slow", "fast", "top"):
        return {}
    slow = g.pace == "slow"
    out = {}
    if g.pace == "top":  # "as fast as you can": its speeds at the top of their ranges
        return {keys[p.name]: p.max for p in motif.params if keys.get(p.name) and keys[p.name] not in fixed
                and p.max is not None and (p.name in PACED or p.name.endswith("_speed"))}
    for p in motif.params:
        key = keys.get(p.name)
        if key is None or key in fixed or p.type != "float" or not isinstance(defaults.get(key), (int, float)):
            continue
        d = float(defaults[key])
        lo = p.min if p.min is not None else 0.0
        hi = p.max if p.max is not None else 2 * d
        if p.name in PACED or p.name.endswith("_speed"):
            value = lo + (d - lo) * SLOW_SPEED if slow else d + (hi - d) * FAST_SPEED
        elif p.name in _CYCLE_TIMES:
            value = d * (SLOW_TIME if slow else FAST_TIME)
        else:
            continue
        out[key] = round(min(hi, max(lo, value)), 3)
    return out


def _speed_from_time(motif: Skill, g: Grounding, keys: dict[str, str], fixed: dict, defaults: dict) -> dict:
    """"Two slow nods, each taking about two seconds": a down-and-up motion with a stated time and no time
    parameter of its own moves at the speed that takes that long (down and back up: twice its depth)."""
    depth = next((p for p in motif.params if p.name == "depth" and p.unit == "rad"), None)
    speed = next((p for p in motif.params if p.name == "speed" and p.unit == "rad/s"), None)
    if depth is None or speed is None or len(g.durations_s) != 1 or "speed" not in keys or keys["speed"] in fixed \
            or any(p.unit == "s" for p in motif.params) or g.durations_s[0] <= 0:
        return {}
    d = float(fixed.get(keys.get("depth", ""), defaults.get(keys.get("depth", ""), depth.default)))
    value = 2 * d / g.durations_s[0]
    lo = speed.min if speed.min is not None else value
    hi = speed.max if speed.max is not None else value
    return {keys["speed"]: round(min(hi, max(lo, value)), 3)}


TAKES = re.compile(r"\b(?:takes?|taking|lasts?|lasting|over)\s+(?:about\s+|around\s+|roughly\s+|some\s+)?(?:\d|a\s|one|two|three|"
                   r"four|five|six|half)", re.IGNORECASE)


def _whole_time(motif: Skill, g: Grounding, keys: dict[str, str], fixed: dict, defaults: dict) -> dict:
    """"A slow bow that takes about three seconds": a down-hold-up motion whose whole takes the time said, half of it
    moving (down and back up: twice its depth) and half held."""
    depth = next((p for p in motif.params if p.name == "depth" and p.unit == "rad"), None)
    speed = next((p for p in motif.params if p.name == "speed" and p.unit == "rad/s"), None)
    hold = next((p for p in motif.params if p.unit == "s" and "hold" in p.name), None)
    if depth is None or speed is None or hold is None or len(g.durations_s) != 1 or not {"speed", hold.name} <= set(keys):
        return {}
    total = g.durations_s[0]
    d = float(fixed.get(keys.get("depth", ""), defaults.get(keys.get("depth", ""), depth.default)))
    value = min(speed.max or 9.0, max(speed.min or 0.0, 2 * d / (0.5 * total)))
    return {keys["speed"]: round(value, 3), keys[hold.name]: round(max(0.0, total - 2 * d / value), 2)}


def _distance_from_time(motif: Skill, g: Grounding, keys: dict[str, str], fixed: dict, defaults: dict) -> dict:
    """"Move forward slowly for three seconds": a drive with a time and no distance goes speed x time."""
    dist = next((p for p in motif.params if p.name in ("metres", "distance") and p.type == "float"), None)
    speed = next((p for p in motif.params if p.name == "speed"), None)
    if dist is None or speed is None or g.distances_m or len(g.durations_s) != 1 or keys.get(dist.name) in fixed:
        return {}
    if dist.name not in keys or motif.group != "motif" and not dist.required:
        return {}
    v = fixed.get(keys.get("speed", ""), defaults.get(keys.get("speed", ""), speed.default))
    value = float(v) * g.durations_s[0] * (-1.0 if "backward" in g.directions and dist.min is not None
                                            and dist.min < 0 else 1.0)
    lo = dist.min if dist.min is not None else value
    hi = dist.max if dist.max is not None else value
    return {keys[dist.name]: round(min(hi, max(lo, value)), 3)}


def _turn_speed(motif: Skill) -> tuple[Param, Param, float] | None:
    """A turn's amount (degrees, or whole turns) and its speed in rad/s, with how many degrees one unit of the
    amount is; None for a motif that is no such turn (or has a time of its own)."""
    speed = next((p for p in motif.params if p.name == "speed" and p.unit == "rad/s"), None)
    amount = next((p for p in motif.params if p.name in ("degrees", "angle") and p.unit == "deg"), None)
    per = 1.0
    if amount is None:  # (a robot's own rotate(angle): radians, + to the left)
        amount, per = next((p for p in motif.params if p.name == "angle" and p.unit == "rad"), None), math.degrees(1.0)
    if amount is None:
        amount, per = next((p for p in motif.params if p.name == "turns"), None), 360.0
    if speed is None or amount is None or any(p.unit == "s" for p in motif.params) or "depth" in {
            p.name for p in motif.params}:
        return None
    return amount, speed, per


def _angle_from_time(motif: Skill, g: Grounding, keys: dict[str, str], fixed: dict, defaults: dict) -> dict:
    """"Rotate to your right for three seconds": a turn with a time and no angle turns at its speed that long;
    "a full circle, slowly enough that it takes about ten seconds": with an angle too, the speed that takes that
    long. Results stay within the motif's ranges."""
    turning = _turn_speed(motif)
    if turning is None or len(g.durations_s) != 1 or g.durations_s[0] <= 0:
        return {}
    amount, speed, per = turning
    if amount.name not in keys or speed.name in keys and keys[speed.name] in fixed and not g.angles_deg:
        return {}
    t = g.durations_s[0]
    if g.angles_deg or g.counts and amount.name == "turns":
        if speed.name not in keys:
            return {}
        deg = float(fixed.get(keys[amount.name], defaults.get(keys[amount.name], amount.default))) * per
        value = math.radians(deg) / t
        return {keys[speed.name]: round(min(speed.max or value, max(speed.min or 0.0, value)), 3)}
    v = float(fixed.get(keys[speed.name], defaults.get(keys[speed.name], speed.default))) if speed.name in keys \
        else float(speed.default)
    deg = math.degrees(v * t) / per
    if amount.unit == "rad" and amount.min is not None and amount.min < 0:  # signed: right is negative
        if not {"left", "right"} & set(g.directions):
            return {}
        deg = -deg if "right" in g.directions else deg
    lo, hi = amount.min if amount.min is not None else deg, amount.max if amount.max is not None else deg
    value = min(hi, max(lo, deg))
    return {keys[amount.name]: round(value) if amount.type == "int" else round(value, 3)}


def _fresh(key: str, taken: dict) -> str:
    """``key``, or ``key_2``, ``key_3``, ... : the first name not yet a behaviour parameter."""
    name, n = key, 2
    while name in taken:
        name, n = f"{key}_{n}", n + 1
    return name


def _amounts(motif: Skill, g: Grounding, keys: dict[str, str], fixed: dict, defaults: dict) -> dict:
    """"Back up a little": a small part of the step's distance or angle; "briefly flash": one repeat, a short
    time. Stated values stay as stated; results stay within the motif's ranges."""
    out = {}
    for p in motif.params:
        key = keys.get(p.name)
        if g.still and p.name == "still" and key is not None and key not in fixed:
            out[key] = True  # "stay still until they have finished": a wait without moving
            continue
        if key is None or key in fixed or p.type not in ("float", "int") or isinstance(defaults.get(key), bool):
            continue
        d = defaults.get(key)
        if not isinstance(d, (int, float)):
            continue
        if g.little and p.name in ("metres", "distance", "degrees", "angle"):
            value = d * LITTLE
        elif g.brief and p.name == "times":
            value = 1
        elif g.brief and p.name in ("seconds", "duration", "hold_s", "on_s"):
            value = d * BRIEF if d > 0 else BRIEF_S
        else:
            continue
        lo = p.min if p.min is not None else value
        hi = p.max if p.max is not None else value
        value = min(hi, max(lo, value)) if value >= 0 else max(-hi, min(-lo, value)) if lo >= 0 else min(hi, max(lo, value))
        out[key] = int(round(value)) if p.type == "int" else round(float(value), 3)
    return out


LITTLE, BRIEF, BRIEF_S = 0.4, 0.6, 0.5  # "a little": this part of the default amount; "briefly": of the default time
TOWARD_SHARE = 0.35  # "turn your head to the left": this share of a signed angle's range that way (pan: 52 deg)


def _toward(motif: Skill, g: Grounding, keys: dict[str, str], fixed: dict, defaults: dict) -> dict:
    """"Keep your head turned to the left" with a robot skill that takes a signed angle ("+ is left"): the angle
    that way, when the instruction says the side but not how far."""
    sides = [d for d in g.directions if d in ("left", "right", "up", "down")]
    if not sides or g.angles_deg or motif.group == "motif":
        return {}
    out = {}
    for p in motif.params:
        key = keys.get(p.name)
        if key is None or key in fixed or p.type != "float" or p.unit != "rad" or p.min is None or p.max is None \
                or not p.min < 0 < p.max:
            continue
        plus = re.search(r"\+\s+is\s+(left|right|up|down)\b", motif.doc + " " + (p.doc or ""))
        if plus is None or {sides[0], plus.group(1)} not in ({"left", "right"}, {"up", "down"}, {sides[0]}):
            continue
        out[key] = round(TOWARD_SHARE * (p.max if sides[0] == plus.group(1) else p.min), 3)
    return out


@cache
def _reactions() -> tuple[tuple[str, str], ...]:
    import tomllib
    from importlib import resources

    text = resources.files("genem.pipeline").joinpath("social", "reactions.toml").read_text(encoding="utf-8")
    return tuple((r["when"], r["respond"]) for r in tomllib.loads(text)["reaction"])


def _stated_kinds(g: Grounding) -> set[str]:
    kinds = set()
    for kind, present in (("color", g.colours), ("count", g.counts), ("distance", g.distances_m),
                          ("angle", g.angles_deg), ("duration", g.durations_s), ("text", g.speech),
                          ("sound", g.sounds), ("side", [d for d in g.directions if d in ("left", "right")]),
                          ("brightness", g.brightness), ("gap", g.gaps_s), ("spot", g.spot_m), ("fraction", g.part_way)):
        if present:
            kinds.add(kind)
    return kinds


def _param_kinds(m: Skill) -> set[str]:
    kinds = set()
    for p in m.params:
        n = p.name
        if n in ("color", "colour"):
            kinds.add("color")
        elif n in ("times", "turns") or n.endswith("_times"):
            kinds.add("count")
        elif n in ("metres", "distance"):
            kinds.add("distance")
        elif n in ("degrees", "angle"):
            kinds.add("angle")
        elif n in ("seconds", "duration"):
            kinds.add("duration")
        elif n == "text":
            kinds.add("text")
        elif n == "sound":
            kinds.add("sound")
        elif n == "side":
            kinds.add("side")
        elif n == "brightness":
            kinds.add("brightness")
        elif re.search(r"gap|interval|pause|between", n) and p.unit != "m":
            kinds.add("gap")
        elif p.unit == "m":  # translate(forward=..., left=...): a distance, and "left" a side too
            kinds.add("distance")
            if n == "left":
                kinds.add("side")
    names = {p.name for p in m.params}
    if {"depth", "speed"} <= names and not any(p.unit == "s" for p in m.params):  # how long a nod takes
        kinds.add("duration")
    if "fraction" in names:  # a share of the way
        kinds.add("fraction")
    if {"forward", "left"} <= names:  # a spot ahead and to one side
        kinds.add("spot")
    if "times" in names and names & set(_CYCLE_TIMES):  # a repeated motif repeats for a stated time
        kinds.add("duration")
    return kinds


def imperative_verb(low: str) -> bool:
    """The clause starts with an everyday verb of command ("give", "wave", "stay")."""
    return bool(low.split()) and low.split()[0] in IMPERATIVE_VERBS


def _words(clause: str) -> str:
    return " ".join(re.findall(r"[a-z]+", clause.lower()))


def _names(said: str, m: Skill, verb: bool = False) -> bool:
    """The clause (its ``_words``) says the motif's name outright ("nod slowly", "look around"), or with ``verb``
    its first word ("wave back" for wave_hello); a plural says it too ("three chimes")."""
    # ("drive in a circle", "turn to the person": a few small words between the name's words say it too)
    spoken = r"(?:\s+(?:a|an|the|in|to|at|your|their|them|his|her|its)){0,2}\s+".join(m.name.split("_"))
    return bool(re.search(rf"\b(?:{spoken}|{m.name.split('_')[0]})(?:e?s)?\b" if verb else rf"\b{spoken}(?:e?s)?\b", said))


def _side_default(m: Skill) -> str:
    """The side a motif turns to when none is said."""
    return next((str(p.default) for p in m.params if _sided(p) and p.default in ("left", "right")), "left")


def _sided(p: Param) -> bool:
    """A choice between left and right ("which front leg"): a side the instruction states picks it."""
    return bool(p.choices) and {"left", "right"} <= set(p.choices)


def _in_range(p, value) -> bool:
    if p is None or isinstance(value, (str, bool)):
        return True
    return (p.min is None or value >= p.min) and (p.max is None or value <= p.max)


def _start_value(p):
    if p.choices:
        return p.choices[0]
    if p.type == "str":
        return "Hello."
    if p.type == "bool":
        return False
    lo = p.min if p.min is not None else 0.0
    hi = p.max if p.max is not None else lo + 1.0
    value = 0.0 if lo <= 0.0 <= hi else (lo + hi) / 2
    return int(round(value)) if p.type == "int" else float(value)


__all__ = ["Composer", "clauses", "imperative", "query"]  # clauses and imperative: from genem.pipeline.clauses
