"""Grounding: a deterministic reading of what an instruction states outright, which binds the later stages.

What it reads: counts ("three times", "twice", "four blinks"), colours (the robot's colour names), directions,
distances and angles with units ("one metre", "60 cm", "90 degrees", "half a turn"), durations ("for 3 seconds"),
speech the robot is told to say (quoted, or reported: "tell them the taxi has arrived") and prohibitions ("you
cannot speak", "without a sound", "don't move your head", "no lights", "stand completely still").

Number words go through text2num (``alpha2digit``). Measured here, it misses "twice"/"once"/"thrice", "and a
half", "half a turn", "a quarter turn" and "a metre", and turns "one second" into "1 2nd" (ordinal); those are
handled before it runs.
"""

from __future__ import annotations

import itertools
import re

from pydantic import BaseModel, Field

from genem.pipeline.clauses import branch_labels, clauses
from genem.robots.common import COLORS, SOUNDS
from genem.robots.description import RobotDescription

# action words a count can belong to, and the canonical action
ACTIONS = {"nod": "nod", "nods": "nod", "nodding": "nod", "shake": "shake", "shakes": "shake", "blink": "blink",
           "blinks": "blink", "flash": "blink", "flashes": "blink", "beep": "beep", "beeps": "beep", "wave": "wave",
           "waves": "wave", "bow": "bow", "bows": "bow", "chime": "chime", "chimes": "chime", "spin": "spin",
           "spins": "spin", "say": "say", "repeat": "say", "look": "look", "glance": "look", "turn": "turn",
           "play": "sound", "sound": "sound", "sounds": "sound", "alert": "sound", "pulse": "blink",
           # ("turn a full circle, beeping three times": the count is the beeps')
           "beeping": "beep", "chiming": "chime", "flashing": "blink", "blinking": "blink", "sounding": "sound",
           "saying": "say", "bowing": "bow", "waving": "wave", "shaking": "shake", "spinning": "spin"}
def _action(word: str) -> str:
    """The action a counted noun names ("nods", "flashes"), or ""."""
    return ACTIONS.get(word) or ACTIONS.get(word.rstrip("s"), "")


UNITS = {"metre": ("m", 1.0), "metres": ("m", 1.0), "meter": ("m", 1.0), "meters": ("m", 1.0), "m": ("m", 1.0),
         "centimetre": ("m", 0.01), "centimetres": ("m", 0.01), "centimeter": ("m", 0.01),
         "centimeters": ("m", 0.01), "cm": ("m", 0.01), "degree": ("deg", 1.0), "degrees": ("deg", 1.0),
         "turn": ("deg", 360.0), "turns": ("deg", 360.0), "second": ("s", 1.0), "seconds": ("s", 1.0),
         "sec": ("s", 1.0), "secs": ("s", 1.0), "minute": ("s", 60.0), "minutes": ("s", 60.0),
         "step": ("m", 0.3), "steps": ("m", 0.3), "pace": ("m", 0.5), "paces": ("m", 0.5),  # a step: about 30 cm
         "ms": ("s", 0.001), "msec": ("s", 0.001), "millisecond": ("s", 0.001), "milliseconds": ("s", 0.001),
         # the units people in the US type: a foot is 30.48 cm, a yard 91.44 cm, an inch 2.54 cm
         "foot": ("m", 0.3048), "feet": ("m", 0.3048), "ft": ("m", 0.3048), "yard": ("m", 0.9144),
         "yards": ("m", 0.9144), "yd": ("m", 0.9144), "yds": ("m", 0.9144), "inch": ("m", 0.0254),
         "inches": ("m", 0.0254)}
# "a tenth of a turn", "an eighth of a circle": the share of a full turn
TURN_SHARES = {"half": 0.5, "third": 1 / 3, "quarter": 0.25, "fifth": 0.2, "sixth": 1 / 6, "eighth": 0.125,
               "tenth": 0.1, "twelfth": 1 / 12}
DIRECTIONS = {"left": "left", "right": "right", "up": "up", "upwards": "up", "down": "down", "downwards": "down",
              "forward": "forward", "forwards": "forward", "ahead": "forward", "backward": "backward",
              "backwards": "backward", "back": "backward", "around": "around", "towards": "towards",
              "toward": "towards", "away": "away", "clockwise": "right", "counterclockwise": "left",
              "anticlockwise": "left"}
# "up" after these is part of a phrasal verb ("light up", "cheer them up", "hang up"), not a direction
UP_PARTICLE = {"back", "light", "lights", "glow", "shine", "lit", "settle", "them", "him", "her", "it", "everyone", "hang",
               "hangs", "pick", "give", "show", "shows", "hurry", "speak", "line", "catch", "wake", "wakes", "get",
               "gets", "open", "opens", "set", "fill", "sum", "make", "cheer", "tidy", "clean"}
# words that name a capability group after a negation ("without moving your head", "no lights")
GROUP_OF = {"speak": ["speech"], "speaking": ["speech"], "talk": ["speech"], "talking": ["speech"],
            "say": ["speech"], "saying": ["speech"], "words": ["speech"], "word": ["speech"], "voice": ["speech"],
            "speech": ["speech"], "sound": ["sound"], "sounds": ["sound"], "beep": ["sound"], "beeps": ["sound"],
            "noise": ["sound"], "noises": ["sound"], "chime": ["sound"], "audio": ["sound"], "beeping": ["sound"],
            "chiming": ["sound"], "chimes": ["sound"],
            "light": ["light"], "lights": ["light"], "led": ["light"], "leds": ["light"], "lamp": ["light"],
            "glow": ["light"], "head": ["head"], "body": ["body"], "wheels": ["base"],
            "lighting": ["light"], "lit": ["light"], "flashing": ["light"], "blinking": ["light"],
            "glowing": ["light"], "base": ["base"], "legs": ["base"], "feet": ["base"], "move": ["base"], "moving": ["base"],
            "moves": ["base"], "budge": ["base"],
            # going somewhere, not turning on the spot ("don't leave your spot", "without driving off")
            "drives": ["travel"], "walks": ["travel"], "leave": ["travel"], "leaving": ["travel"], "drive": ["travel"],
            "driving": ["travel"], "walk": ["travel"], "walking": ["travel"], "wander": ["travel"], "roam": ["travel"], "ask": ["speech"], "asking": ["speech"],
            "call": ["speech"], "calling": ["speech"], "shout": ["speech"], "shouting": ["speech"],
            # what it takes to distract or disturb someone: anything they would hear or see
            "distract": ["speech", "sound", "light"], "distracting": ["speech", "sound", "light"],
            "disturb": ["speech", "sound", "light"], "disturbing": ["speech", "sound", "light"]}
NEGATIONS = {"not", "no", "never", "without", "cannot", "can't", "don't", "dont", "won't", "nor", "instead", "avoid",
             "avoiding", "refrain", "refraining", "except"}
SPEECH_VERBS = (r"(?:say|repeat|tell\s+(?:them|him|her|me|everyone|the\s+\w+)|announce|reply|answer|ask|shout|whisper|speak|"
                r"call(?:\s+out)?|yell|cry\s+out|exclaim|greet\s+(?:them|him|her)\s+with|count(?:\s+down|\s+up)?|out\s+loud|"
                r"aloud|read(?:\s+out)?|(?:the\s+)?(?:single\s+|one\s+)?words?)")
PARTICIPLE = re.compile(r"\b(?:saying|says|said|asks|asked|tells|told)\b")
# body-part nouns: after a negation or in "keep your head still", they say which part is meant
PARTS = {"head", "body", "base", "wheels", "legs", "feet", "light", "lights", "led", "leds", "lamp"}
MOVE_VERBS = {"move", "moving", "moves", "budge"}
STAY_PUT = re.compile(r"\b(?:stay|remain|staying|remaining)\s+(?:(?:right\s+|exactly\s+|just\s+)?where\s+you\s+are|put|"
                      r"in\s+(?:your\s+)?place|on\s+(?:the|your)\s+spot|right\s+there|right\s+here|"
                      r"(?:behind|at|by)\s+(?:the|your)\s+(?:counter|desk|till|post|station|stand|spot|table))\b|"
                      r"\b(?:don't|do\s+not|never|without)\s+(?:leave|leaving|move\s+(?:from|off)|moving\s+(?:from|off))\s+"
                      r"(?:your|this|the)\s+(?:spot|place|post|station|position|counter|desk)\b|"
                      # "congratulate her from where you are": done from here, not by going over
                      r"\bfrom\s+(?:right\s+)?(?:where\s+you\s+(?:are|stand|sit)|your\s+(?:spot|place|post|station))\b")
# "keep your base where it is", "leaving your legs planted": that part stays as it is
PART_KEPT = re.compile(r"(?:\b(?:keep|keeping|leave|leaving)\s+(?:your|the|its)\s+|(?:^|[,;(]\s*|\b(?:with|and)\s+)(?:your\s+|the\s+)?)"
                       r"(?P<part>base|wheels|legs|feet)\s+(?:(?:exactly\s+|right\s+|just\s+)?where\s+(?:it\s+is|they\s+are)|"
                       r"(?:perfectly\s+|completely\s+)?still|in\s+place|put|planted|fixed|"
                       r"steady|stays\s+put|stays\s+still)\b")  # ("..., base still, ...": a designer's note)
# "with your head only", "using just your head", "only your head moves"
HEAD_ONLY = re.compile(r"\b(?:with|using)\s+(?:only\s+|just\s+)?(?:your|its)\s+head\s+(?:only|alone)\b|"
                       r"\b(?:with|using)\s+(?:only|just)\s+(?:your|its)\s+head\b|\bonly\s+(?:your|its)\s+head\b")
SILENT = re.compile(r"\b(?:silent(?:ly)?|quiet(?:ly)?|in silence|without (?:making )?(?:a|any) (?:sound|word|noise)s?|"
                    r"making no (?:sound|noise)s?)\b")
# how fast the instruction says to move ("nod slowly", "a quick glance"); "fast asleep" is not a pace
SLOW = re.compile(r"\b(?:slow(?:ly|er)?|gentl[ey]|gently|calm(?:ly)?|gradual(?:ly)?|leisurely|unhurried(?:ly)?|"
                  r"lazily|lazy|languid(?:ly)?|creep(?:s|ing)?|inch(?:es|ing)?|crawl(?:s|ing)?|tiptoe(?:s|ing)?)\b")
# "as fast as you can", "at full speed": the fastest the step goes
TOP_SPEED = re.compile(r"\b(?:as\s+fast\s+as\s+(?:you|it)\s+(?:can|possibly\s+can)|as\s+fast\s+as\s+possible|at\s+(?:full|top|maximum|max)\s+"
                       r"speed|flat\s+out|full\s+tilt)\b", re.IGNORECASE)
FAST = re.compile(r"\b(?:quick(?:ly|er)?|fast(?:er)?(?!\s+asleep)|rapid(?:ly)?|brisk(?:ly)?|swift(?:ly)?|"
                  r"hurried(?:ly)?|energetic(?:ally)?|speedy|speedily|hast(?:y|ily))\b")
# how the light shows, by the words for it; the first one said wins
LIGHT_PATTERNS = (("pulse", r"\bpuls(?:e|es|ed|ing)\b|\bbreath(?:e|es|ing)\b|\bthrob(?:s|bing)?\b"),
                  ("blink", r"\bblink(?:s|ed|ing)?\b|\bflash(?:es|ed|ing)?\b|\bstrob(?:e|es|ing)\b"),
                  ("solid", r"\bsteady\b|\bsolid\b|\bconstant(?:ly)?\b|\bsteadily\b"))
STILL = re.compile(r"\b(?:stand|stay|keep|remain|hold|standing|staying|keeping|remaining)\s+(?:\w+\s+){0,2}?"
                   r"(perfectly|completely|totally)?\s*still\b")


TRAVEL = "travel"  # a prohibition narrower than a skill group: going anywhere, not turning on the spot


def turns_in_place(skill) -> bool:
    """A base skill that only turns the robot where it stands (rotate, face_person): its docstring says so."""
    return "in place" in (skill.doc or "")


class Grounding(BaseModel):
    """What an instruction states outright (see the module docstring)."""

    counts: list[tuple[str, int]] = Field(default_factory=list)  # (action or "", n)
    colours: list[str] = Field(default_factory=list)
    not_colours: list[str] = Field(default_factory=list)  # "any colour except red": never shown
    directions: list[str] = Field(default_factory=list)
    distances_m: list[float] = Field(default_factory=list)
    angles_deg: list[float] = Field(default_factory=list)
    durations_s: list[float] = Field(default_factory=list)
    speech: list[str] = Field(default_factory=list)
    sounds: list[str] = Field(default_factory=list)  # the robot's sound names mentioned
    brightness: list[float] = Field(default_factory=list)  # "half brightness", "at 30% brightness", "dimly"
    speeds_mps: list[float] = Field(default_factory=list)  # "no faster than 20 centimetres a second", "at 0.3 m/s"
    # the least distance to keep from people: "never come within a metre of them", "a wide berth" (1 m)
    clearance_m: list[float] = Field(default_factory=list)
    # the time between repeats: "three chimes two seconds apart", "with a one-second pause between them"
    gaps_s: list[float] = Field(default_factory=list)
    # a spot given by two legs from where the robot stands: (metres ahead, metres to the left); "a metre in front of
    # you and a metre to your right" is (1, -1); empty when not said
    spot_m: list[float] = Field(default_factory=list)
    # the share of the way to go towards someone: "go about halfway towards them" 0.5, "a third of the way" 0.33
    part_way: list[float] = Field(default_factory=list)
    prohibited: list[str] = Field(default_factory=list)  # capability groups ruled out
    unheard: bool = False  # "they are hard of hearing", "wearing headphones": a signal must be one they can see
    brief: bool = False  # "briefly", "a brief flash": as short as the step can be
    little: bool = False  # "a little", "slightly", "a bit": a small amount of the step's motion
    still: bool = False  # "don't move a thing until they've hung up": the step (a wait) is done without moving
    pace: str = ""  # "slow" ("slowly", "gently"), "fast" ("quickly", "a quick glance"), "top" ("as fast as you can"); "" when not said
    light_pattern: str = ""  # "pulse", "blink" or "solid", when the words say how the light shows
    alongside: bool = Field(default=False, exclude=True)
    # (a composed step) it runs only if someone comes within this many metres first ("only wake up if someone
    # comes near you"); 0: unconditional
    only_if_near_m: float = Field(default=0.0, exclude=True)
    # (a composed step) the branch it runs in: "" always, "ahead" / "there" / "waves" only if someone stands in front /
    # is near / waves, "!ahead"... only if not (genem.pipeline.clauses.branch_labels)
    when: str = Field(default="", exclude=True)

    def empty(self) -> bool:
        return not any(self.model_dump().values())

    def count_for(self, action: str) -> int | None:
        """The stated count of ``action`` (or the only unattached count)."""
        hits = [n for a, n in self.counts if a == action]
        if hits:
            return hits[0]
        loose = [n for a, n in self.counts if a == ""]
        return loose[0] if len(loose) == 1 and len(self.counts) == 1 else None

    def refused(self, robot: RobotDescription) -> set[str]:
        """The robot's skills in the prohibited groups (``travel``: the base skills that go somewhere, not those
        that turn it in place)."""
        return {s.name for s in robot.skills if s.group in self.prohibited
                or (TRAVEL in self.prohibited and s.group == "base" and not turns_in_place(s))}

    def summary(self) -> str:
        parts = []
        if self.counts:
            parts.append("counts " + ", ".join(f"{a or 'times'} x{n}" for a, n in self.counts))
        for label, values, unit in (("colours", self.colours, ""), ("not colours", self.not_colours, ""),
                                    ("directions", self.directions, ""),
                                    ("distances", self.distances_m, " m"), ("angles", self.angles_deg, " deg"),
                                    ("durations", self.durations_s, " s"), ("clearance", self.clearance_m, " m"),
                                    ("gaps", self.gaps_s, " s"), ("spot (ahead, left)", self.spot_m, " m"),
                                    ("share of the way", self.part_way, "")):
            if values:
                parts.append(f"{label} " + ", ".join(f"{v:g}{unit}" if isinstance(v, float) else str(v)
                                                     for v in values))
        if self.sounds:
            parts.append("sounds " + ", ".join(self.sounds))
        if self.speech:
            parts.append("say " + "; ".join(repr(s) for s in self.speech))
        if self.pace:
            parts.append(f"pace {self.pace}")
        if self.brief:
            parts.append("brief")
        if self.little:
            parts.append("a little")
        if self.still:
            parts.append("without moving")
        if self.light_pattern:
            parts.append(f"light pattern {self.light_pattern}")
        if self.prohibited:
            parts.append("no " + ", ".join(self.prohibited))
        return "; ".join(parts) or "nothing stated outright"


# --- reading -------------------------------------------------------------------------------------------------------


def _quotes(text: str) -> list[tuple[int, int, str]]:
    """Quoted spans (start, end, inner text): double quotes, curly quotes, and single quotes not inside words."""
    spans = []
    for pattern in (r'"([^"]+)"', r"\u201c([^\u201d]+)\u201d", r"\u2018([^\u2019]+)\u2019",
                    r"(?<![A-Za-z])'((?:[^']|(?<=[A-Za-z])'(?=[A-Za-z]))+?)'(?![A-Za-z])"):
        spans += [(m.start(), m.end(), m.group(1).strip()) for m in re.finditer(pattern, text)]
    return sorted(spans)


def _speech(text: str, reported: list[str] | None = None) -> list[str]:
    """The words to say. ``reported``: gets the instruction's own words of each reported telling ("that you'll be
    with them in a minute"), which state no values of the robot's steps."""
    by_name = re.search(r"\s+(?:by\s+(?:(?:his|her|their)\s+)?name|using\s+(?:his|her|their)\s+name)\b", text, re.IGNORECASE)
    if by_name:  # "ask her by name to let you through": the request, then the name said with it
        out = _speech(text[:by_name.start()] + text[by_name.end():], reported)
        name = re.search(r"\b(?:Mr|Mrs|Ms|Miss|Dr|Doctor|Professor|Prof|Sister|Father|Captain|Officer|Nurse)\.?\s+[A-Z][a-z]+"
                         r"|(?<=\bcalled\s)[A-Z][a-z]+|(?<=\bnamed\s)[A-Z][a-z]+", text)
        if not out and name and re.search(r"\b(?:greet|welcome|hail)\b", text, re.IGNORECASE):
            out = [f"Hello, {name.group(0)}!"]  # "greet him by name"
        elif out and name:
            out[0] = f"{name.group(0)}, {out[0][0].lower()}{out[0][1:]}" if not out[0].startswith("I") else \
                f"{name.group(0)}, {out[0]}"
        return out
    out = []
    low = text.lower()
    for start, _end, inner in _quotes(text):
        before = low[max(0, start - 60):start]
        clause = re.split(r"[.;!?]", before)[-1]
        if re.search(r"\bspell(?:s|ing)?\b(?:\s+out)?", clause) and re.fullmatch(r"[A-Za-z]+", inner.strip()):
            out += [c.upper() for c in inner.strip()]  # "spell out the word 'robot'": one letter at a time
        elif re.search(rf"\b{SPEECH_VERBS}\b", clause) and not PARTICIPLE.search(clause):
            out.append(inner.rstrip())
        elif re.search(r",\s*(?:and\s+)?(?:saying|calling\s+out|announcing)\s*$", clause) and not re.search(
                r"\b(?:person|someone|somebody|they|he|she|man|woman|people|child|kid|visitor|guest|who|everyone)\b", clause):
            out.append(inner.rstrip())  # "drive forward one metre, saying 'Coming through' twice on the way": the robot's
    if not out:  # reported speech: "tell them (that) the taxi has arrived", "announce that ...", "ask them to ..."
        plain = without_manner(text)
        for m in REPORTED.finditer(plain):  # each telling in turn
            before = _same_sentence(plain.lower(), m.start())
            if PARTICIPLE.search(before) or _purpose(plain.lower(), m.start()) or \
                    re.search(r"\b(?:don't|do\s+not|never|without|mustn't|shouldn't)\s+(?:\w+\s+)?$", before):
                continue  # ("don't ask them to move": no telling)
            # ("beep once to ask them to step aside": the beep asks, no words)
            # the words end at the next clause, not at a comma before when or where ("..., at four o'clock")
            words = re.split(r",?\s+(?:and\s+)?then\b|,\s+(?!(?:at|in|on|by|from|until|around|tomorrow|today|tonight|"
                             r"this|next|near|beside|behind|opposite|across|past|outside|inside|under|just|right|but\s+(?:not|only))\b)",
                             m.group("words").strip())[0].strip()
            if m.group("verb4") and re.search(r"\b(?:they|he|she|someone|somebody|people|who|person|guest|visitor|"
                                               r"customer|\w+ers?)\s+(?:\w+ly\s+)?$", before):
                continue  # "when they ask whether you got it": the person asks, not the robot
            checking = bool(m.group("verb4"))  # "check that she is Ms Okafor": asked, as a question
            if checking and not re.match(r"(?:whether|if)\b", words, re.IGNORECASE):
                words = "whether " + re.sub(r"^that\s+", "", words, flags=re.IGNORECASE)
            asking = (m.group("verb") or "").lower() in ("ask", "invite", "request") or checking
            question = asking and re.match(r"(?:whether|if)\s+(?:they|he|she|you)\b", words, re.IGNORECASE)
            suggesting = re.match(r"suggest|propose", m.group("verb") or m.group("verb3") or "", re.IGNORECASE)
            if suggesting and len(words.split()) >= 2:  # "suggest they take a coffee break": a suggestion
                out.append(_suggested(words))
                if reported is not None:
                    reported.append(words)
                continue
            if asking and re.match(r"for\s+\w", words, re.IGNORECASE) and not re.match(
                    r"for\s+(?:some\s+)?(?:help|a\s+hand|assistance)\b", words, re.IGNORECASE):
                # "ask them for their ticket": what they are asked to give
                thing = re.sub(r"^(?:his|her)\b", "your", _to_listener(words[4:].strip()))
                out.append(f"Could I have {thing}, please?")
                if reported is not None:
                    reported.append(words)
                continue
            if not question and re.match(r"(?:before|when|once|after|as\s+soon\s+as|while|until|if|now|right\s+away|"
                                         r"quickly|immediately|straight\s+away)\b", words, re.IGNORECASE):
                words = ""  # "let them know before they get too far away": when, not what
            if re.match(r"(?:with|by|using|through|via)\b", words, re.IGNORECASE) or re.search(
                    r"\b(?:with|using|by\s+giving)\s+(?:exactly\s+|just\s+|only\s+)?(?:a|an|one|two|three|\d+|a\s+single|a\s+couple\s+of)\s+"
                    r"(?:\w+\s+)?(?:beeps?|chimes?|sounds?|flash(?:es)?|blinks?|nods?|gestures?|waves?|glow|light)\b", words, re.IGNORECASE):
                words = ""  # "let them know with a quick nod that ...", "ask them ... with one beep": no words
            if asking and not question and not words.lower().startswith("to "):
                words = ""  # "ask them what...": no words to say as written
            about = (m.group("about") or "").strip().lower() == "about"
            if len(words.split()) >= (1 if about else 2):
                said = _as_said(words, asking=asking, reminding=(m.group("verb") or "").lower() == "remind")
                verb = (m.group("verb") or "").lower()
                out.append((f"Just a reminder about {said[0].lower()}{said[1:]}" if verb == "remind" else
                            f"Let me tell you about {said[0].lower()}{said[1:]}") if about else said)
                if reported is not None:
                    reported.append(words)
    if not out:  # speech acts named, not quoted: "wish them a happy birthday", "say goodbye", "apologise"
        for pattern, words in SPEECH_ACTS:
            m = re.search(pattern, low)
            if m and re.match(r"\s+(?:with|using|by)\s+(?:nothing\s+but|only|just|no\s+more\s+than)\b", low[m.end():]):
                continue  # "say hello with nothing but a soft glow": the glow says it, no words
            if m and not PARTICIPLE.search(_same_sentence(low, m.start())) and not _purpose(low, m.start()):
                out.append(words(m) if callable(words) else words)
                break
    if not out:  # "... left their umbrella next to you. Let them know": what they should know is what they left
        told = re.search(r"\b(?:let\s+(?:them|him|her|everyone|the\s+\w+)\s+know|tell\s+(?:them|him|her|everyone|the\s+\w+)"
                         r"(?=\s*(?:[.,;!?]|$|and\b|then\b|before\b|when\b|as\b|once\b|now\b|quickly\b|right\b|immediately\b))|alert\s+(?:them|him|her)|"
                         r"(?:call|shout)\s+(?:after|out\s+to)\s+(?:them|him|her)|"
                         r"(?:get|catch|attract)\s+(?:their|his|her)\s+attention)\b", low)
        thing = re.search(r"\b(left|leaves|forgot|forgets|forgotten|dropped|drops)\s+(?:their|his|her)\s+([a-z]+)", low)
        if told and thing:
            verb = {"forgotten": "forgot", "leaves": "left", "forgets": "forgot", "drops": "dropped"}.get(
                thing.group(1), thing.group(1))
            out.append(f"Excuse me, you {verb} your {thing.group(2)}!")
        elif told:  # "Your battery is low. Let the person know": what the sentence before says of the robot
            before = [x.strip() for x in re.split(r"[.;!?]", text[:told.start()]) if x.strip()]
            if before and re.match(r"(?:your|you\s+are|you're|you\s+have|you've|you\s+will|you'll|you\s+can(?:not|'t)?)\b",
                                   before[-1], re.IGNORECASE):
                out.append(_as_said(before[-1]))
    if not out:  # "ask them how you can help" -> "How can I help?", "ask what they need" -> "What do you need?"
        m = re.search(r"\bask\s+(?:(?:them|him|her|everyone|the\s+\w+)\s+)?(?:\w+ly\s+)?(?P<wh>how|what|where|when|why|who|which)(?:\s+|(?='s\b))"
                      r"(?P<rest>[^.;!?,\"]+)", without_manner(text), re.IGNORECASE)
        if m and not PARTICIPLE.search(_same_sentence(low, m.start())):
            out.append(re.sub(r"^(\w+) 's\b", r"\1's", _wh_question(m.group("wh"), m.group("rest"))))  # "what's wrong"
    if not out:  # "offer to help", "offer them your help": the everyday words for it
        if re.search(r"\boffer\s+(?:to\s+help|(?:them|him|her)\s+(?:your\s+|some\s+)?help|(?:your\s+)?help|assistance)\b", low):
            out.append("Can I help you?")
    if not out:  # "then say excuse me", "say that you are ready": short unquoted words after "say"
        m = UNQUOTED_SAY.search(low)
        if m and re.search(r"\b(?:with|using|by)\s+(?:nothing|only|just)\b", m.group("words")):
            m = None  # "say hello with nothing but a soft glow": the glow says it
        if m and not PARTICIPLE.search(_same_sentence(low, m.start())) and not _purpose(low, m.start()):
            words = _bare_words(m.group("words"))
            if m.group("that"):
                out.append(_as_said(words))
            elif 0 < len(words.split()) <= 6:
                words = re.sub(r"\bi\b", "I", words)
                end = "?" if re.match(r"(?:can|could|may|shall|do|are|is|will|would|how|what|where)\b", words) else \
                    "!" if len(words.split()) <= 3 else "."
                out.append(words[0].upper() + words[1:] + end)
    thought = re.search(r"\b(?:thinking|thinks|thought|believing|sure)\s+(?:that\s+)?(?:you're|you\s+are)\s+(an?)\s+([a-z]+)", low)
    if thought:  # "thinking you're a taxi. Let her know you're not one": not a taxi
        out = [re.sub(r"\bnot\s+one\b", f"not {thought.group(1)} {thought.group(2)}", w) for w in out]
    return out


# who is told: a pronoun, "everyone", or "the <noun>" ("tell the visitor ...")
_PEOPLE = (r"(?:person|people|man|woman|men|women|child|children|kid|kids|visitor|guest|customer|user|boy|girl|group|"
           r"team|staff|doctor|nurse|patient|friend|student|teacher|driver|worker|owner|lady|gentleman|passenger)s?")
_LISTENER = rf"(?:them|him|her|me|us|everyone|everybody|people|the\s+(?:\w+\s+)?{_PEOPLE}|the\s+\w+)" \
            rf"(?:\s+(?:in|at|on|by)\s+the\s+(?:\w+\s+)?\w+(?=\s+(?:to|that|about|whether|if)\b))?(?:\s+\w+ly)?"
REPORTED = re.compile(
    rf"\b(?:(?P<verb>tell|inform|remind|ask|invite|request|warn|alert|suggest\s+to)\s+{_LISTENER}|(?P<verb2>let)\s+{_LISTENER}\s+know|"
    rf"(?P<verb3>announce|explain|suggest|propose)|(?P<verb4>ask|check|find\s+out|make\s+sure)(?=\s+(?:whether|if|that)\s+"
    rf"(?:they|he|she|you)\b))\s+(?:(?:right|straight)\s+away\s+|at\s+once\s+|now\s+|(?=\w+ly\s+(?:that|about)\b)\w+ly\s+)?"
    rf"(?P<about>(?:that|about)\s+)?"
    # (the words end where the next telling starts: "ask them to sit, and tell them the doctor is coming")
    rf"(?P<words>(?:(?!(?:,\s*(?:and\s+)?|\s+and\s+)(?:then\s+)?(?:tell|ask|remind|inform|let\s+\w+\s+know|invite|"
    rf"announce)\s)[^.;!?\"(])+)",
    re.IGNORECASE)
# the listener's point of view, from the instruction's: "tell them their taxi is here" -> "your taxi is here"
_VIEWPOINT = [(r"\byou\s+are\b", "I am"), (r"\byou're\b", "I'm"), (r"\byou'll\b", "I'll"),
              (r"\byou\s+(?=(?:will|would|can|could|should|must|have|had|were|was|do|did|need|want|may|might)\b)",
               "I "), (r"^you\b", "I"), (r"\byour\b", "my"), (r"\byours\b", "mine"),
              (r"\byou\b", "me"), (r"\bthey\s+are\b", "you are"), (r"\bthey're\b", "you're"),
              (r"\btheir\b", "your"), (r"\btheirs\b", "yours"), (r"\bthemselves\b", "yourself"),
              (r"\bthey\b", "you"), (r"\bthem\b", "you")]


def _to_listener(text: str) -> str:
    """The words from the listener's point of view ("their taxi is here" -> "your taxi is here")."""
    for i, (p, _) in enumerate(_VIEWPOINT):  # placeholders first, so a swapped word is not swapped back
        text = re.sub(p, f"\x00{i}\x00", text, flags=re.IGNORECASE)
    return re.sub("\x00(\\d+)\x00", lambda m: _VIEWPOINT[int(m.group(1))][1], text)


def _suggested(words: str) -> str:
    """"(that) they take a coffee break" -> "Maybe you could take a coffee break."; "a short walk" or "going for a
    walk" -> "How about a short walk?"."""
    said = _to_listener(re.sub(r"^that\s+", "", words.strip(), flags=re.IGNORECASE)).rstrip(" .")
    said = re.sub(r"\b(?:his|her)\b", "your", said)
    subject = re.match(r"(?:you|he|she)\s+(?:should\s+|could\s+|might\s+|try\s+)?(\w+?)(?:s)?\b(.*)$", said)
    if subject and subject.group(1) not in ("a", "an", "the"):
        return f"Maybe you could {subject.group(1)}{subject.group(2)}."
    return f"How about {said}?"


def _as_said(words: str, asking: bool = False, reminding: bool = False) -> str:
    """Reported words as the robot would say them: from the listener's point of view, a request as a question."""
    said = _to_listener(words.strip())
    if re.match(r"not\s+to\s", said):  # "remind him not to run", "tell them not to touch it"
        rest = re.sub(r"\b(?:his|her)\b", "your", said[7:])
        return f"Please remember not to {rest}." if reminding else f"Please don't {rest}."
    if re.match(r"to\s", said):  # "remind them to take an umbrella", "tell them to wait here"
        said = ("please remember " + said) if reminding else said[3:] if asking else ("please " + said[3:])
        said = re.sub(r"\b(?:his|her)\b", "your", said)
    question = re.match(r"(?:whether|if)\s+(?P<rest>.+)$", said, re.IGNORECASE)
    if question:  # "ask them whether they need directions" -> "Do you need directions?"
        rest = question.group("rest").rstrip(" ?.")
        rest = re.sub(r"^(?:you|he|she)'d\b", "you would", rest)  # "whether they'd like to sit down"
        rest = re.sub(r"^you're\b", "you are", rest)
        rest = re.sub(r"^you've\b", "you have", rest)
        rest = re.sub(r"^you'll\b", "you will", rest)
        rest = re.sub(r"^(?:he|she)'s\b", "you are", rest)
        rest = re.sub(r"^(?:he|she)\s+is\b", "you are", rest)
        rest = re.sub(r"^(?:he|she)\s+has\b", "you have", rest)
        rest = re.sub(r"^(?:he|she)\s+(can|could|will|would|should|may|might|was|had)\b", r"you \1", rest)
        rest = re.sub(r"^(?:he|she)\s+(\w+?)s\b", r"you \1", rest)
        rest = re.sub(r"\b(?:his|her)\b", "your", rest)
        aux = re.match(r"you\s+(are|can|could|will|would|have|had|were|should|may|might|want\s+to)\b(.*)$", rest)
        if aux and aux.group(1) == "have" and not re.match(r"\s+(?:\w+ed|\w+en|been|got|seen|done|had|made|met|left|lost|"
                                                            r"found|brought|bought|heard|read|come|gone)\b", aux.group(2)):
            return f"Do you have{aux.group(2)}?"  # "whether they have their ticket": have is the verb itself
        if aux:
            return f"{aux.group(1).split()[0].capitalize()} you{' to' if aux.group(1).startswith('want') else ''}{aux.group(2)}?" \
                if not aux.group(1).startswith("want") else f"Do you want to{aux.group(2)}?"
        if re.match(r"you\s+\w+", rest):
            return f"Do {rest}?"
        return f"Excuse me, {rest}?"
    if asking:
        said = re.sub(r"^(?:please\s+remember\s+)?to\s+", "", said)
        return f"Could you please {said}?"
    return said[0].upper() + said[1:] + "."


UNQUOTED_SAY = re.compile(
    r"\bsay\s+(?!(?:something|anything|nothing|it|so|this|a\s+word|a\s+few|some|what|how|why|who)\b)"
    rf"(?P<that>that\s+)?(?P<words>[a-z0-9' ,]+?)(?:\s+to\s+{_LISTENER})?(?:\s+\w+ly)?"
    r"(?=\s*[.;!?]|,?\s+(?:and|then|while|before|but|as|when|once|after)\b|\s*$)")


_GESTURES = re.compile(r"\b(?:nod|nods|nodding|shake|shaking|wave|waving|blink|blinking|flash|flashing|bow|bowing|point|"
                       r"pointing|gesture|tilt|tilting|beep|beeping|chime|spin|wiggle|wag|glow|shrug|lift|raise|use|"
                       r"beeps|chimes|flashes|blinks|bows|waves|shakes|gestures|sound|sounds|noise|noises|signal)\b")


def _purpose(low: str, start: int) -> bool:
    """"Shake your head to say no", "wave to say goodbye": the gesture says it (no words) when "say" is a purpose
    after a gesture in the same sentence."""
    before = re.split(r"[.;!?]", low[:start])[-1]
    return bool(re.search(r"\bto\s+$", before)) and bool(_GESTURES.search(before))


def _bare_words(words: str) -> str:
    """The words of an unquoted "say ...", without the next order after a comma ("say excuse me, blink yellow")
    or how often and when ("say excuse me twice", "say hello first")."""
    from genem.pipeline.clauses import IMPERATIVE_VERBS

    pieces = [p.strip() for p in words.split(",")]
    kept = [pieces[0]]
    for piece in pieces[1:]:
        if piece.split() and piece.split()[0] in IMPERATIVE_VERBS:
            break
        kept.append(piece)
    words = ", ".join(kept).strip(" ,")
    return re.sub(r"(?:\s+(?:twice|once|thrice|again|first|last|now|too|as\s+well|\d+\s+times|"
                  r"(?:one|two|three|four|five|six)\s+times|(?:one|two|three)\s+more\s+times?))+$", "", words)


def _wh_question(wh: str, rest: str) -> str:
    """"how" + "you can help" -> "How can I help?": the listener's point of view, the verb before its subject."""
    said = rest.strip()
    said = re.sub(r"^(?:he|she)\s+is\b", "they are", said)
    said = re.sub(r"^(?:he|she)\s+has\b", "they have", said)
    said = re.sub(r"^(?:he|she)\s+(can|could|will|would|should|may|might|was|had)\b", r"they \1", said)
    said = re.sub(r"^(?:he|she)\s+(\w+?)s\b", r"they \1", said)  # "she needs" -> "they need": then swapped to "you"
    said = _to_listener(said)
    said = re.sub(r"^(?:he|she)\b", "you", said)
    said = re.sub(r"\b(?:his|her)\b", "your", said)
    said = re.sub(r"^me\b", "I", said)
    head = wh.capitalize()
    aux = re.match(r"(I|you|we)\s+(can|could|will|would|should|may|might|am|are|is|have|has|was|were|need\s+to)\b(.*)$",
                   said)
    if aux:
        return f"{head} {aux.group(2)} {aux.group(1)}{aux.group(3)}?"
    pronoun = re.match(r"(\w+)\s+(it|this|that|they|you)\s+(is|are|was|were)$", said)
    if pronoun:  # "time it is" -> "What time is it?"
        return f"{head} {pronoun.group(1)} {pronoun.group(3)} {pronoun.group(2)}?"
    copula = re.match(r"(.+?)\s+(is|are|was|were)$", said)
    if copula:  # "your name is" -> "What is your name?"
        return f"{head} {copula.group(2)} {copula.group(1)}?"
    verb = re.match(r"(I|you|we)\s+(\w+)(.*)$", said)
    if verb:
        return f"{head} do {verb.group(1)} {verb.group(2)}{verb.group(3)}?"
    return f"{head} {said}?"


def without_manner(text: str) -> str:
    """"Ask them, in a friendly way, whether ...": the manner between commas is not part of what is said."""
    return re.sub(r",\s*(?:in\s+an?\s+\w+\s+(?:way|manner|voice|tone)|\w+ly)\s*,", " ", text)


def _same_sentence(low: str, start: int) -> str:
    """The 20 characters before ``start``, cut at a sentence end ("...something you said. Apologise")."""
    return re.split(r"[.;!?]", low[max(0, start - 20):start])[-1]


# conventional words for speech acts an instruction names without quoting them
_COUNT_TO = {w: i for i, w in enumerate(["", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"])
             if w} | {str(i): i for i in range(2, 11)}
# a greeting, farewell or thanks said in another language ("say hello back to them in Spanish")
_IN_LANGUAGE = {"spanish": ("¡Hola!", "¡Adiós!", "¡Gracias!"), "french": ("Bonjour !", "Au revoir !", "Merci !"),
                "german": ("Hallo!", "Auf Wiedersehen!", "Danke!"), "italian": ("Ciao!", "Arrivederci!", "Grazie!"),
                "portuguese": ("Olá!", "Adeus!", "Obrigado!"), "dutch": ("Hallo!", "Tot ziens!", "Dank je!"),
                "japanese": ("Konnichiwa!", "Sayōnara!", "Arigatō!")}


def _in_language(m: re.Match) -> str:
    hello, bye, thanks = _IN_LANGUAGE[m.group("lang")]
    act = (m.group("act") or m.group("act2") or "hello").lower()
    return thanks if act.startswith("thank") else bye if re.match(r"good\s?bye|bye|farewell", act) else hello


SPEECH_ACTS = [
    (r"\b(?:(?:say|wish\s+(?:them|him|her))\s+(?P<act>hello|hi|goodbye|good\s?bye|bye|thank\s+you|thanks|good\s+morning)|"
     r"(?P<act2>greet|welcome|thank)\s+(?:them|him|her|everyone|the\s+\w+))(?:\s+back)?(?:\s+to\s+(?:them|him|her|everyone))?"
     r"\s+in\s+(?P<lang>" + "|".join(_IN_LANGUAGE) + r")\b", _in_language),
    (r"\bcongratulat(?:e|es|ing)\b", "Congratulations!"),
    (r"\bcall\s+(?:them|him|her|the\s+\w+)\s+back\b", "Please come back!"),
    (r"\bwish\s+(?:them|him|her|everyone|the\s+\w+)\s+(?:a\s+|an\s+)?([a-z' ]+?)(?=[.,;!?]|\s+and\b|\s+then\b|$)",
     lambda m: _wished(m.group(1))),
    (r"\bsay\s+(?:a\s+)?(hello|hi|goodbye|good\s?bye|bye|sorry|thank\s+you|thanks|yes|no|good\s+night|"
     r"good\s+morning|welcome)\b", lambda m: m.group(1).capitalize() + "!"),
    # "bid them good night", "bid the guests farewell": the greeting named is said
    (r"\bbid\s+(?:them|him|her|everyone|the\s+\w+)\s+(?:a\s+)?(good\s?night|good\s?bye|goodbye|farewell|good\s+morning|"
     r"good\s+evening|good\s+afternoon|welcome|adieu)\b", lambda m: m.group(1).capitalize() + "!"),
    (r"\bapologi[sz]e\b", "I am sorry."),
    (r"\bexcuse\s+(?:yourself|itself)\b", "Excuse me, I have to go."),
    (r"\bthank\s+(?:them|him|her|the\s+\w+)\b", "Thank you!"),
    # "pay them a compliment on their new look": the compliment itself
    (r"\b(?:pay|give)\s+(?:them|him|her|the\s+\w+)\s+a\s+compliment\s+(?:on|about)\s+(?:their|his|her)\s+([a-z ]+?)"
     r"(?=[.,;!?]|\s+as\b|\s+and\b|\s+before\b|\s+when\b|$)", lambda m: f"I love your {m.group(1).strip()}!"),
    (r"\bcompliment\s+(?:them|him|her|the\s+\w+)\s+on\s+(?:their|his|her)\s+([a-z ]+?)(?=[.,;!?]|\s+as\b|\s+and\b|$)",
     lambda m: f"I love your {m.group(1).strip()}!"),
    # "count to three for them": the numbers, said
    (r"\bcount\s+(?:out\s+loud\s+|aloud\s+|up\s+|out\s+)*(?:from\s+(?:one|1)\s+)?to\s+(two|three|four|five|six|seven|eight|nine|ten|"
     r"[2-9]|10)\b",
     lambda m: ", ".join(["One", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"][:_COUNT_TO[
         m.group(1)]]) + "!"),
    # "introduce yourself in a sentence or two": who the robot is
    (r"\bintroduce\s+(?:yourself|itself)\b", "Hello, I'm a robot. Nice to meet you!"),
    # "agree to it", "say you'll do it": yes, in everyday words
    (r"\b(?:agree|agrees|consent)(?:\s+to\s+(?:it|that|this|do\s+it|help))?\b(?!\s+with\b)", "Yes, of course!"),
    # "ask them for help", "ask someone for a hand": the everyday words for it
    (r"\bask\s+(?:(?:them|him|her|someone|somebody|anyone|the\s+\w+)\s+)?for\s+(?:some\s+)?(?:help|a\s+hand|assistance)\b",
     "Could you help me, please?"),
]


def _wished(what: str) -> str:
    """"wish them luck" -> "Good luck!", "wish her a safe trip" -> "Have a safe trip!", "wish them a happy
    birthday" -> "Happy birthday!"."""
    what = what.strip()
    if re.fullmatch(r"(?:the\s+)?(?:best\s+of\s+)?luck|well", what, re.IGNORECASE):
        return "Good luck!" if "luck" in what.lower() else "All the best!"
    if re.match(r"(?:happy|merry|good|bon)\b", what, re.IGNORECASE):
        return what.capitalize() + "!"
    return f"Have a {what}!" if re.match(r"(?:nice|great|safe|lovely|good|wonderful|pleasant|fun|relaxing)\b", what,
                                         re.IGNORECASE) else what.capitalize() + "!"


AT_LEAST_MARGIN = 1.25  # "at least 2 seconds" is held 2.5 s: past the least, not just at it


def _prepare_numbers(text: str) -> str:
    """Rewrite what text2num misses, then let it turn number words into digits."""
    t = text.lower().replace("\u2019", "'")
    t = re.sub(r"\b(\w+)-(metres?|meters?|centimetres?|centimeters?|cm|degrees?|seconds?|minutes?)\b", r"\1 \2", t)
    t = re.sub(r"(\d+(?:\.\d+)?)\s*(?:\u00b0|deg\b)", r"\1 degrees", t)  # "45°", "45 deg"
    t = re.sub(r"(?<![\d.])(\d{1,3}(?:\.\d+)?)\s*(?:s|secs?)\b(?!')", r"\1 seconds", t)  # "1.5 s", "3s", "2 secs"
    # "left 90, then right 180": a bare number after a side is an angle
    t = re.sub(r"\b(left|right)\s+(\d{2,3})\b(?!\s*(?:%|percent|m\b|cm\b|metres?|meters?|centimet|seconds?|times|degrees?))",
               r"\1 \2 degrees", t)
    t = re.sub(r"\b(\d+)\s*[x\u00d7](?=\s|[.,;!?]|$)", r"\1 times", t)  # "3x", "4 ×"
    t = re.sub(r"\b(?:one|a)\s+(?:last|final)\s+time\b", "1 times", t)  # "and nod one last time"
    # "no faster than 20 centimetres a second", "at 0.3 m/s": a speed, not a distance and a second
    t = re.sub(r"\b(\d+(?:\.\d+)?)\s*(cm|centimetres?|centimeters?|m|metres?|meters?)\s*(?:/\s*s(?:ec)?\b|per\s+second|"
               r"(?:a|each|every|1)\s+second|a\s+sec\b)",
               lambda m: f"{float(m.group(1)) * (0.01 if m.group(2).startswith('c') else 1.0):g} mps", t)
    # "three turns of 120 degrees": a 120-degree turn, three times (not three full turns)
    t = re.sub(r"\b(\w+)\s+turns\s+of\s+(\d+(?:\.\d+)?)\s*(?:degrees?|deg)\b", r"turn \2 degrees \1 times", t)
    # "turn left until you're facing backwards": half a turn
    t = re.sub(r"\buntil\s+you(?:'re|\s+are)?\s+fac(?:e|es|ing)\s+(?:backwards|the\s+other\s+way|the\s+way\s+you\s+came|"
               r"behind\s+you|the\s+opposite\s+(?:way|direction))\b", "180 degrees", t)
    t = re.sub(r"\btwice\b", "2 times", t)
    t = re.sub(r"\bthrice\b", "3 times", t)
    t = re.sub(r"(?<!\bat\s)\bonce\b(?!\s+(?:they|the|you|he|she|it|a|an|everyone|someone|people|we|i)\b)",
               "1 times", t)  # not "all at once"
    t = re.sub(r"\bthree[\s-]quarters?\s+(?:of\s+a\s+)?turn\b", "0.75 turn", t)  # "three quarters of a turn"
    t = re.sub(r"\b(?:a\s+)?quarter(?:\s+of\s+a)?\s+turn\b", "0.25 turn", t)
    t = re.sub(rf"\b(?:a|an|one)\s+({'|'.join(TURN_SHARES)})\s+of\s+a\s+(?:full\s+)?(?:turn|circle|rotation|revolution)\b",
               lambda m: f"{round(TURN_SHARES[m.group(1)], 4):g} turn", t)
    t = re.sub(r"\bhalf\s+(?:a\s+)?turn\b", "0.5 turn", t)
    t = re.sub(r"\b(?:a\s+)?full\s+(?:turn|circle)\b|\ball\s+the\s+way\s+(?:a)?round\b", "1 turn", t)
    t = re.sub(r"\bhalf\s+(?:a\s+)?(metre|meter|second|minute)\b", r"0.5 \1", t)
    t = re.sub(r"\b(?:a\s+(?:good\s+)?|one\s+)(metre|meter|second|minute)\s+and\s+a\s+half\b", r"1.5 \1s", t)
    t = re.sub(r"\b(?:a|one|another|one\s+more)\s+(metre|meter|second|minute)\b", r"1 \1", t)
    # "back up a foot", "a yard or so": a length; not "lift a foot", "tap a foot"
    t = re.sub(r"(?<!\blift\s)(?<!\braise\s)(?<!\btap\s)(?<!\bstamp\s)(?<!\bshake\s)(?<!\bput\s)(?<!\bset\s)(?<!\bwave\s)"
               r"\b(?:a|one|another)\s+(foot|yard|inch)\b", r"1 \1", t)
    t = re.sub(r"\b(\d+(?:\.\d+)?)-(foot|feet|yards?|inch(?:es)?)\b", r"\1 \2", t)  # "a 3-foot gap"
    t = re.sub(r"\b(?:a|the\s+first|the\s+last|the\s+next)\s+couple\s+(?:of\s+)?(?=(?:more\s+)?(?:times|seconds?|metres?|meters?|minutes?|nods|blinks|"
               r"beeps|flashes|steps)\b)", "2 ", t)
    # "half a dozen flashes", "a dozen beeps", "a pair of nods"
    t = re.sub(r"\bhalf\s+a\s+dozen\b", "6", t)
    t = re.sub(r"\b(?:a|one)\s+dozen\b", "12", t)
    t = re.sub(r"\ba\s+pair\s+of\b", "2", t)
    t = re.sub(r"\ba\s+single\b", "1", t)  # "a single nod"
    t = re.sub(r"\ba\s+few\s+(?=(?:more\s+)?(?:times|seconds|metres|meters|minutes|nods|blinks|beeps|flashes)\b)", "3 ", t)
    t = re.sub(r"\bseveral\s+(?=(?:more\s+)?(?:times|nods|blinks|beeps|flashes|chimes|shakes|bows)\b)", "4 ", t)
    t = re.sub(r"\bcounter[\s-]clockwise\b|\banti[\s-]clockwise\b", "counterclockwise", t)
    t = re.sub(r"\bseconds\b", "SECSUNIT", t)  # text2num reads "second" as an ordinal
    t = re.sub(r"\bsecond\b", "SECUNIT", t)
    try:
        from text_to_num import alpha2digit

        t = alpha2digit(t, "en", threshold=0)
    except ImportError:  # pragma: no cover - an install without text2num reads digits only
        pass
    t = t.replace("SECSUNIT", "seconds").replace("SECUNIT", "second")
    t = re.sub(r"\b(\d+)\s+and\s+a\s+half\b", lambda m: f"{int(m.group(1)) + 0.5}", t)
    # "a metre and a half", "two seconds and a half": the half belongs to the number before the unit
    t = re.sub(r"\b(\d+(?:\.\d+)?)\s+(metres?|meters?|seconds?|minutes?|turns?|steps?|paces?)\s+and\s+a\s+half\b",
               lambda m: f"{float(m.group(1)) + 0.5:g} {m.group(2)}", t)
    # "one metre twenty", "2 metres 50": the centimetres after the unit (as "a metre and a half" above)
    t = re.sub(r"\b(\d+)\s+(metres?|meters?)\s+(\d{1,2})\b(?!\s*(?:%|centimetres?|centimeters?|cm|metres?|meters?|m\b|"
               r"seconds?|minutes?|degrees?|times|turns?|steps?|paces?|percent))",
               lambda m: f"{int(m.group(1)) + int(m.group(3)) / 100:g} {m.group(2)}", t)
    # "hold it for at least two seconds": a margin over the least time, as a person would keep
    t = re.sub(r"\b(?:at\s+least|no\s+less\s+than|not\s+less\s+than)\s+(\d+(?:\.\d+)?)\s+(seconds?|minutes?)\b",
               lambda m: f"{round(float(m.group(1)) * AT_LEAST_MARGIN, 2):g} {m.group(2)}", t)
    return t


# "two seconds apart", "a 1 second pause between each", "with 3 seconds in between", "every 2 seconds"
GAP = re.compile(r"(?P<n>\d+(?:\.\d+)?)\s+(?P<unit>seconds?|s)\b(?:\s+(?:apart|in\s+between|between\s+"
                 r"(?:each|them|every|the)\b)|\s+(?:gap|pause|break|wait)s?\s+(?:in\s+)?between\b)|"
                 r"\bevery\s+(?P<n2>\d+(?:\.\d+)?)\s+(?P<unit2>seconds?)\b")
OVER_SHOULDER_DEG = 90.0  # a look over one's shoulder turns the gaze about a right angle
WIDE_BERTH_M = 1.0  # "give them a wide berth", "plenty of room": the distance a person would keep, unstated
_AMOUNT = r"(?P<n>\d+(?:\.\d+)?)\s+(?P<unit>metres?|meters?|m|centimetres?|centimeters?|cm|steps?|paces?)"
CLEARANCE = [re.compile(rf"\b(?:within|closer\s+than|nearer\s+than)\s+{_AMOUNT}"),
             re.compile(rf"\b(?:at\s+least|a\s+good|a\s+safe)\s+{_AMOUNT}\s+(?:away|from|between|clear)\b"),
             re.compile(r"\b(?:a\s+wide\s+berth|plenty\s+of\s+(?:room|space)|a\s+lot\s+of\s+(?:room|space))\b")]


def _actions_before(words: list[str], i: int) -> str:
    for w in reversed(words[max(0, i - 8):i]):
        if w in ACTIONS:
            return ACTIONS[w]
    return ""


_COUNT_PHRASE = (r"(?:once|twice|thrice|(?:\d+|one|two|three|four|five|six|seven|eight|nine|ten|a\s+dozen)\s+times|"
                 r"(?:\d+(?:\.\d+)?|one|two|three|four|five|six|seven|eight|nine|ten|a|half\s+a)\s+(?:metres?|meters?|cm|"
                 r"centimetres?|seconds?|secs|degrees?|deg))")
_VALUE = rf"(?:{_COUNT_PHRASE}|{'|'.join(COLORS)})"
# "nod twice, no, wait, make that three times": the value said last replaces the one it corrects
CORRECTION = re.compile(rf"\b(?P<old>{_VALUE})\s*(?:[\u2014\u2013-]+|,|\.\.\.)?\s*(?:(?:wait|hmm|um|er)\b[\s,.!]*)*"
                        rf"(?:(?:(?:no|sorry|oops|actually|or\s+rather|rather)\b[\s,.!]*)+(?:(?:wait|hmm|um)\b[\s,.!]*)*"
                        rf"(?:make\s+(?:that|it)\s+|i\s+mean\s+|let's\s+say\s+|say\s+)?|make\s+(?:that|it)\s+|i\s+mean\s+)"
                        rf"(?P<new>{_VALUE})\b\s*(?P<sep>[\u2014\u2013-]+|,)?", re.IGNORECASE)
# "blink red four times. Actually, scratch that: blue instead of red, but still four blinks."
SCRATCH = re.compile(rf"(?:^|(?<=[.;!?])|,)\s*(?:(?:actually|no|wait|sorry|oops|hmm|on\s+second\s+thoughts?)[\s,]+)*"
                     rf"(?:scratch|forget|cancel|ignore|strike)\s+that\b[\s:,.\u2014\u2013-]*(?:make\s+it\s+|use\s+|go\s+with\s+)?"
                     rf"(?P<new>{_VALUE})(?:\s+instead(?:\s+of\s+(?P<old>{_VALUE}))?)?\b(?:[,\s]+(?:but\s+)?(?:still|again)\b[^.;!?]*)?"
                     r"(?P<end>\s*[.;!?])?", re.IGNORECASE)


def corrected(instruction: str) -> str:
    """The instruction with its own corrections made: "nod twice, no, make that three times" is "nod three times";
    "blink red ... Actually, scratch that: blue instead of red" is "blink blue ..."."""
    quoted = [(a, b) for a, b, _ in _quotes(instruction)]

    def outside(m: re.Match) -> bool:  # words to say are said as written, corrections and all
        return not any(a <= m.start() < b for a, b in quoted)

    text = CORRECTION.sub(lambda m: m.group("new") + ("," if m.group("sep") == "," else "") + " " if outside(m)
                          else m.group(0), instruction)
    quoted = [(a, b) for a, b, _ in _quotes(text)]
    m = SCRATCH.search(text)
    if m and m.start() > 0 and outside(m):
        before, new = text[:m.start()], m.group("new")
        kind = "colour" if new.lower() in COLORS else "count"
        old = m.group("old")
        if old:
            before = re.sub(rf"\b{re.escape(old)}\b", new, before, flags=re.IGNORECASE)
        else:  # the last value of the same kind before it
            pattern = rf"\b(?:{'|'.join(COLORS)})\b" if kind == "colour" else rf"\b{_COUNT_PHRASE}\b"
            hits = list(re.finditer(pattern, before, re.IGNORECASE))
            if hits:
                h = hits[-1]
                before = before[:h.start()] + new + before[h.end():]
        before = before.rstrip()
        if m.group("end"):  # the correction was a sentence of its own
            before += "" if before.endswith((".", "!", "?", ";")) else m.group("end").strip()
        text = before + " " + text[m.end():].lstrip()
    text = _shorthand(text, [(a, b) for a, b, _ in _quotes(text)])
    text = _listed(text)
    return re.sub(r"\s+([.,;!?])", r"\1", re.sub(r"\s{2,}", " ", text)).strip()


def _listed(text: str) -> str:
    """Steps written as a list ("1. Switch your light to orange.\n2. Drive forward ...", "- nod\n- beep") as
    sentences, and a polite aside of manner ("drive forward (slowly, please)") as the manner."""
    if re.search(r"(?m)^\s*(?:\(?\d{1,2}[.):]|[-*\u2022])\s+\S", text):
        items = [re.sub(r"^\s*(?:\(?\d{1,2}[.):]|[-*\u2022])\s+", "", line).strip() for line in text.splitlines()]
        text = " ".join(i if i.endswith((".", "!", "?", ";", ":")) else i + "." for i in items if i)
    return re.sub(r"\s*\(\s*((?:(?:please|thanks|thank\s+you|\w+ly)\s*,?\s*)+)\)",
                  lambda m: " " + " ".join(w for w in re.findall(r"\w+ly", m.group(1))), text, flags=re.IGNORECASE)


# "let them know you'll be a minute (if you can't talk, a beep and a yellow glow will do)": what to do instead of
# speaking, said for a body without a voice
NO_VOICE = re.compile(r"(?:,\s*|\s*\(\s*|(?<=[.;!?])\s*|^)(?:(?:or|and|but)\s*,?\s*)?(?:if|when)\s+you\s+(?:can't|cannot|can\s+not|"
                      r"are\s+unable\s+to|aren't\s+able\s+to|are\s+not\s+able\s+to|have\s+no\s+(?:voice|way)\s+to|"
                      r"don't\s+have\s+a\s+voice(?:\s+to)?|lack\s+a\s+voice(?:\s+to)?)\s+(?:talk|speak|say\s+(?:it|so|that|anything)|"
                      r"use\s+words)(?:\s+out\s+loud)?\s*[,:\u2014\u2013-]?\s*(?:then\s+|instead\s+)?(?P<alt>[^).;!?]*)\)?\s*"
                      r"(?P<end>[.;!?])?", re.IGNORECASE)
# "(a beep or a flash will do if you can't talk)": the same, the stand-in said first
_CANT = (r"(?:can't|cannot|can\s+not|are\s+unable\s+to|aren't\s+able\s+to|are\s+not\s+able\s+to|have\s+no\s+(?:voice|way)\s+to|"
         r"don't\s+have\s+a\s+voice(?:\s+to)?|lack\s+a\s+voice(?:\s+to)?)\s+(?:talk|speak|say\s+(?:it|so|that|anything)|use\s+words)")
NO_VOICE_AFTER = re.compile(rf"\s*(?:\(|[\u2014\u2013]|\s-\s)\s*(?:or\s+)?(?P<alt>[^()\u2014\u2013]*?)\s*,?\s+(?:if|when)\s+you\s+{_CANT}"
                            r"(?:\s+out\s+loud)?\s*(?:\)|[\u2014\u2013]|\s-\s|(?=[.;!?]))\s*(?P<end>[.;!?])?", re.IGNORECASE)
_WILL_DO = re.compile(r"\s+(?:will|would|should|can)\s+(?:do|suffice|work)(?:\s+instead)?\s*$|\s+(?:is|are)\s+(?:fine|enough|ok|okay)"
                      r"(?:\s+instead)?\s*$|\s+instead\s*$", re.IGNORECASE)


def speaks(robot: RobotDescription, instruction: str) -> bool:
    """Whether ``robot`` may talk in ``instruction``: it has a voice and the instruction does not rule it out
    (its "if you can't talk, ..." aside left out, which asks nothing)."""
    if not any(s.group == "speech" for s in robot.skills):
        return False
    return "speech" not in _prohibited(_prepare_numbers(NO_VOICE_AFTER.sub(" ", NO_VOICE.sub(" ", instruction))).lower())


# words for telling or signalling someone without a speech verb ("thank them", "get his attention", "say goodbye")
_TELLING = (r"\b(?:thank|greet|welcome|apologi[sz]e|call|shout|answer|reply|respond|warn|alert|remind|inform|let\s+\w+\s+"
            r"know|(?:get|catch|attract)\s+\w+\s+attention|goodbye|hello|bye)\b")


def for_voice(instruction: str, speaks: bool) -> str:
    """The instruction for a body that can (``speaks``) or cannot talk: "tell them you'll be a minute (if you can't
    talk, a beep will do)" is the telling for the one and "give a beep" for the other."""
    quoted = [(a, b) for a, b, _ in _quotes(instruction)]
    asides = sorted([*NO_VOICE.finditer(instruction), *NO_VOICE_AFTER.finditer(instruction)], key=lambda m: m.start())
    for m in reversed(asides):
        if any(a <= m.start() < b for a, b in quoted) or not m.group("alt").strip():
            continue
        end = m.group("end") or ""
        own = instruction[:m.start()].rstrip().endswith((".", ";", "!", "?"))
        if own:
            end = ""  # a sentence of its own: the one before has its stop
        if speaks:
            instruction = instruction[:m.start()] + end + " " + instruction[m.end():]
            continue
        alt = _WILL_DO.sub("", m.group("alt").strip(" ,"))
        alt = re.split(r"\s+or\s+(?=(?:a|an|one|two|some|just|simply|\w+ing)\b)", alt)[0]  # "a beep or a flash": the one
        if re.match(r"(?:a|an|one|two|three|some|\d+)\b", alt, re.IGNORECASE):
            alt = "give " + alt  # "a quick beep and a yellow glow": what to give
        # what it stands in for: the clause just before ("..., thank them (a happy sound if you can't speak)"), or the
        # sentence before a sentence of its own ("Tell them. If you can't speak, wave.")
        start = max(instruction.rfind(c, 0, m.start()) for c in ".;!?,") + 1
        if not instruction[start:m.start()].strip() and start:
            start = max(instruction.rfind(c, 0, start - 1) for c in ".;!?") + 1
        before = instruction[start:m.start()]
        if not (_speech(before) or re.search(rf"\b{SPEECH_VERBS}\b|{_TELLING}", before.lower())):
            start = m.start()  # no telling before it: the alternative is a step of its own
            alt = (", " if instruction[:start].strip() and not own else " ") + alt
        else:
            alt = (" " if start else "") + alt
        tail = instruction[m.end():]
        stop = end or ("." if own or not tail.strip() else "" if re.match(r"\s*[,;.!?]", tail) else ",")
        instruction = instruction[:start] + alt + stop + " " + tail
    return re.sub(r"\s+([.,;!?])", r"\1", re.sub(r"\s{2,}", " ", instruction)).strip()


_MOVES = r"(?:turn|turns|glance|glances|look|looks|spin|spins|pivot|rotate|shake|tilt|step|lean)"


def _shorthand(text: str, quoted: list[tuple[int, int]]) -> str:
    """A designer's shorthand, written out: "2 nods -> a beep" (then), "L turn 90" / "turn 90 R" (left, right,
    degrees), "(L, R, L, R)" (a list of sides), "@ 20% brightness" (at). Quoted words stay as written."""
    def out(pattern: str, repl) -> None:
        nonlocal text, quoted
        text = re.sub(pattern, lambda m: m.group(0) if any(a <= m.start() < b for a, b in quoted) else (
            repl(m) if callable(repl) else m.expand(repl)), text)
        quoted = [(a, b) for a, b, _ in _quotes(text)]

    out(r"\s*(?:->|\u2192|=>|>>)\s*", ", then ")
    out(r"\s@\s*(?=\d)", " at ")
    side = {"L": "left", "R": "right"}
    out(rf"\b([LR])\s+(?={_MOVES}\b|\d)", lambda m: side[m.group(1)] + " ")
    out(rf"\b({_MOVES})\s+([LR])\b", lambda m: f"{m.group(1)} {side[m.group(2)]}")
    out(rf"\b({_MOVES})\s+(?:(left|right)\s+)?(\d+(?:\.\d+)?)(?!\s*(?:°|deg|degrees?|times|x\b|%|\.\d))(?=\s*(?:[,.;]|$|\s+(?:left|right|and|then)\b))",
        lambda m: f"{m.group(1)} {m.group(2) + ' ' if m.group(2) else ''}{m.group(3)} degrees")
    out(r"\s*\(\s*(?:[LR]|left|right)(?:\s*,\s*(?:[LR]|left|right))+\s*\)", "")  # "(L, R, L, R)": the order, said again
    return text


# one gesture named with an article ("a quick nod", "a single bow of your head", "one slow, reassuring nod")
# "as your white light slowly dims until it goes out", "fade your light out": the light dimmed to dark over a while
FADE_OUT = re.compile(r"\b(?:dim|dims|dimming|dimmed|fade|fades|fading|faded)\s+(?:(?:your|the|its)\s+(?:\w+\s+){0,2}?"
                      r"(?:light|lights|leds?)\s+)?(?:(?:slowly|gradually|gently)\s+)?(?:out|away|down|to\s+(?:nothing|black|"
                      r"dark|off)|until|till|from)\b|\b(?:slowly|gradually|gently)\s+(?:dim|dims|dimming|fade|fades|fading)\b",
                      re.IGNORECASE)
# sets whose size everybody knows, for "once for every day of the week" (the keys are patterns)
SET_SIZES = {r"days?\s+of\s+the\s+week": 7, r"weekdays?|working\s+days?|work\s*days?|school\s+days?": 5,
             r"months?(?:\s+of\s+the\s+year)?": 12, r"seasons?(?:\s+of\s+the\s+year)?": 4,
             r"days?\s+of\s+the\s+weekend": 2, r"colou?rs?\s+of\s+the\s+rainbow": 7, r"continents?": 7,
             r"points?\s+of\s+the\s+compass|compass\s+points?": 4, r"wheels?\s+(?:on|of)\s+a\s+car": 4,
             r"legs?\s+(?:on|of)\s+a\s+(?:dog|cat|table|chair)": 4, r"sides?\s+of\s+a\s+(?:square|box|cube)": 4}
PER_MEMBER = re.compile(r"\b(?:for|on|with)\s+(?:each|every|every\s+single)\s+(?:one\s+of\s+the\s+|of\s+the\s+)?"
                        r"(?P<what>" + "|".join(f"(?:{k})" for k in SET_SIZES) + r")\b")
FLASH_ONCE = re.compile(r"\s*(?:(?:and|then|now|also)\s+)*flash\s+(?:(?:your|the|its)\s+(?:lights?|leds?|light\s+strip)\s+)?"
                        r"(?:a\s+)?(?:(?:bright|brief|quick)\s+)?(?P<c>[a-z]+)(?:\s+(?:again|too|once))?\s*[.!]?\s*")
ONE_ACTION = re.compile(r"\b(?:a|an|1)\s+(?:(?:quick|slow|small|little|short|tiny|brief|single|gentle|deep|low|big|"
                        r"polite|friendly|reassuring|respectful|curt|firm|happy|sad|soft|cheerful|slight|long|proper|"
                        r"green|red|blue|yellow|white|orange|purple|pink|cyan),?\s+){0,3}"
                        r"(?P<w>nod|bow|beep|chime|flash|blink|shake|spin)\b(?!\s+or\s+(?:two|so|more))(?!\s+of\s+(?:the|your)\s+"
                        r"(?:lights?|leds?))(?![^.;!?]*\b(?:now|every|each|from\s+time\s+to\s+time|"
                        r"occasionally|here\s+and\s+there|whenever|while|throughout|along|as\s+long\s+as|until|till)\b)")


def ground(instruction: str, robot: RobotDescription | None = None) -> Grounding:
    """Read ``instruction`` (see the module docstring)."""
    instruction = corrected(instruction)
    if robot is not None and (NO_VOICE.search(instruction) or NO_VOICE_AFTER.search(instruction)):
        instruction = for_voice(instruction, speaks(robot, instruction))
    g = Grounding()
    reported: list[str] = []
    g.speech = _speech(instruction, reported)
    plain = instruction
    for start, end, inner in reversed(_quotes(instruction)):  # words to say are not instructions
        if inner.rstrip() in g.speech:
            plain = plain[:start] + " QUOTE " + plain[end:]
    for words in reported:  # nor are words told ("tell them you'll be a minute": no minute's wait)
        at = plain.lower().find(words.lower())
        if at >= 0 and len(words.split()) >= 2:
            plain = plain[:at] + " QUOTE " + plain[at + len(words):]
    t = _prepare_numbers(plain)
    words = re.findall(r"\d+(?:\.\d+)?|[a-z]+(?:'t)?|[,.;]", t)
    for i, w in enumerate(words):
        nxt = words[i + 1] if i + 1 < len(words) else ""
        if re.fullmatch(r"\d+(?:\.\d+)?", w):
            if nxt in ("st", "nd", "rd", "th"):  # "first", "2nd": an order, not a count
                continue
            n = float(w)
            if nxt == "times" or nxt == "time":
                g.counts.append((_actions_before(words, i), int(n)))
            elif nxt in UNITS:
                kind, k = UNITS[nxt]
                value = round(n * k, 4)
                {"m": g.distances_m, "deg": g.angles_deg, "s": g.durations_s}[kind].append(value)
            elif _action(nxt) and n == int(n):  # "three nods", "two beeps", "two flashes"
                g.counts.append((_action(nxt), int(n)))
            elif i + 2 < len(words) and _action(words[i + 2]) and n == int(n) \
                    and re.fullmatch(r"[a-z]+", nxt) and nxt not in UNITS:  # "two short beeps", "two green flashes"
                g.counts.append((_action(words[i + 2]), int(n)))
        elif w in DIRECTIONS and DIRECTIONS[w] not in g.directions and not (
                w == "up" and i and words[i - 1] in UP_PARTICLE):
            if w == "away" and i and words[i - 1] in ("straight", "right"):
                continue  # "straight away": at once, not a direction
            if w == "right" and (nxt in ("away", "now", "here", "there", "then", "after", "before")
                                 or (i and words[i - 1] == "all")):
                continue  # "right away", "right here", "all right": at once, just there, fine; no side
            if w == "back" and nxt == "up" and i and words[i - 1] in ("get", "gets", "stand", "stands", "sit", "come", "comes",
                                                                      "perk", "wake", "straighten", "spring", "pop"):
                continue  # "get back up": up again, not a reverse
            if w == "back" and nxt not in ("up", "to", "away", ",", ".", "") and nxt not in UNITS:
                continue  # "come back to", "back up": handled as words, not a direction of travel
            if w == "back" and i > 1 and words[i - 1] in ("them", "him", "her") and words[i - 2] in (
                    "call", "calls", "wave", "waves", "beckon", "beckons", "summon", "bring", "invite"):
                continue  # "call him back": to come back, not backwards
            if w == "back" and i and words[i - 1] in ("wave", "waves", "nod", "nods", "smile", "smiles", "wink", "call",
                                                      "say", "beep", "flash", "blink", "greet", "talk", "reply", "it"):
                continue  # "wave back": in return, not backwards
            g.directions.append(DIRECTIONS[w])
    counted = {a for a, _ in g.counts}
    bare = re.fullmatch(r"\s*(?:(?:and|then|now)\s+)+(?P<w>nod|bow|beep|chime|blink|flash|shake)(?:\s+(?:again|too))?\s*[.!]?\s*|"
                        r"\s*(?P<w2>nod|bow|beep|chime|blink|flash|shake)(?:\s+(?:again|too))?\s*", t)
    word = bare and (bare.group("w") or bare.group("w2"))
    if word and not counted and _action(word):
        # "beep; nod; beep", "then nod": a bare verb in a list of steps is one of it ("Nod your head." says no count)
        g.counts.append((_action(word), 1))
        counted.add(_action(word))
    per = PER_MEMBER.search(t)
    if per:  # "beep once for every day of the week": as many as the set has, once each
        size = next(n for k, n in SET_SIZES.items() if re.fullmatch(k, per.group("what")))
        before = re.findall(r"[a-z]+", t[:per.start()])
        action = next((_action(w) for w in reversed(before) if _action(w)), "")
        g.counts = [(a, n) for a, n in g.counts if not (a == action and n == 1)] + [(action, size)]
        counted.add(action)
    flashed = FLASH_ONCE.fullmatch(t)
    if flashed and "blink" not in counted and flashed.group("c") in COLORS:
        # "flash white", "then flash your light red": the verb without a count is one flash ("blink" says no number)
        g.counts.append(("blink", 1))
        counted.add("blink")
    for m in ONE_ACTION.finditer(t):  # "give them a quick nod", "one slow, reassuring nod": one of it
        action = _action(m.group("w"))
        if action and action not in counted:
            g.counts.append((action, 1))
            counted.add(action)
    if re.search(r"\bturn\s+(?:half\s*-?\s*way\s+)?(?:a)?round\b", t) and not g.angles_deg:
        g.angles_deg.append(180.0)
    if re.search(r"\bover\s+(?:your|its|the)\s+(?:left\s+|right\s+)?shoulder\b", t) and not g.angles_deg:
        g.angles_deg.append(OVER_SHOULDER_DEG)  # "look back over your left shoulder": a look well round to that side
    g.colours = sorted((c for c in COLORS if re.search(rf"\b{c}\b", t)), key=lambda c: t.index(c))
    # "in any colour except red", "anything but green": a colour ruled out, not shown
    hues = "|".join(COLORS)
    g.not_colours = [c for c in g.colours if re.search(
        rf"\b(?:except(?:\s+for)?|but|other\s+than|apart\s+from|besides|not|never|no)\s+(?:(?:{hues})\s*(?:,|or|and|nor)\s*)*"
        rf"{c}\b", t)]
    g.colours = [c for c in g.colours if c not in g.not_colours]
    # a sound named by a noun ("a beep", "chime") counts anywhere; one named by a mood word ("happy", "sad") only
    # as a sound ("the sad sound", "play a happy tune", "a sad one"), not in "a happy birthday"
    hits = [(m.start(), m.group(1)) for m in re.finditer(rf"\b({'|'.join(SOUNDS)})(?:s|ing)?\b", t)
            if m.group(1) in ("beep", "chime") or re.match(r"\s+(?:sounds?|tunes?|noises?|ones?|1|jingles?)\b",
                                                           t[m.end():])
            or re.search(r"\b(?:play|sound)(?:s|ing)?\s+(?:a\s+|an\s+|the\s+|your\s+)?$", t[max(0, m.start() - 15):m.start()])]
    g.sounds = [name for _, name in sorted(hits)]  # in the order said, repeats kept
    # a level stated ("half brightness", "30% brightness") wins over the words "dim" and "faint" ("dim your light to
    # half brightness"); of several such words, the lowest ("dim it to a faint blue")
    stated, dim = [], []
    for m in re.finditer(r"\b(half|full|low|(\d+(?:\.\d+)?)\s*(?:%|percent))\s+brightness\b|\b(dim|dimly|faint|faintly)\b",
                         t):
        word = m.group(1) or m.group(3)
        value = {"half": 0.5, "full": 1.0, "low": 0.3, "dim": 0.3, "dimly": 0.3, "faint": 0.2,
                 "faintly": 0.2}.get(word) if not m.group(2) else float(m.group(2)) / 100
        if m.group(3) and FADE_OUT.match(t, m.start()):
            continue  # "dim your light slowly until it goes out": a fade to dark, not a dim level
        if value is not None and 0.0 < value <= 1.0:
            (dim if m.group(3) else stated).append(value)
    # "at about a quarter brightness", "a third of full brightness at most", "three quarters of its brightness"
    # (text2num writes "a third" as "a 3rd")
    ordinal = {"3rd": "third", "4th": "quarter", "5th": "fifth", "6th": "sixth", "8th": "eighth", "10th": "tenth"}
    shares = "|".join([*TURN_SHARES, *ordinal])
    for m in re.finditer(rf"\b(?:(?:a|an|one|1)\s+({shares})|((?:two|2)\s+(?:thirds|3rds)|(?:three|3)\s+quarters))"
                         r"\s+(?:of\s+(?:full|its|the|your|maximum|max)?\s*)?brightness\b", t):
        share = TURN_SHARES[ordinal.get(m.group(1), m.group(1))] if m.group(1) else (
            2 / 3 if "third" in m.group(2) or "3rd" in m.group(2) else 0.75)
        if "full brightness" in m.group(0) and 1.0 in stated:
            stated.remove(1.0)  # ("a third of full brightness": not full)
        stated.append(round(share, 2))
    # "a soft blue light", "a gentle glow": a manner word of the light itself is dim too (not "nod gently")
    hue = "|".join(COLORS)
    for m in re.finditer(rf"\b(soft|softly|gentle|gently|subtle|subtly|muted|pale|low)\s+(?:(?:{hue})\s+)?"
                         rf"(?:light|lights|glow|glowing|colou?r|shine|shining|{hue})\b", t):
        dim.append(0.4)
    for m in re.finditer(rf"\b(?:glow|glows|glowing|shine|shines|shining|light\s+up|lit\s+up)\s+(?:(?:{hue})\s+)?"
                         rf"(?:soft|softly|gently|subtly|faintly)\b", t):  # "glow softly for them"
        dim.append(0.4)
    g.brightness = stated or ([min(dim)] if dim else [])
    g.speeds_mps = [float(v) for v in re.findall(r"(\d+(?:\.\d+)?) mps\b", t)]
    for m in sorted((m for pattern in CLEARANCE for m in pattern.finditer(t)), key=lambda m: m.start()):
        amount = "n" in m.re.groupindex  # a distance to keep is no distance to go
        value = round(float(m.group("n")) * UNITS[m.group("unit")][1], 4) if amount else WIDE_BERTH_M
        if value not in g.clearance_m:
            g.clearance_m.append(value)
        if amount and value in g.distances_m:
            g.distances_m.remove(value)
    for m in GAP.finditer(t):  # a time between repeats is no time to hold anything
        n, unit = (m.group("n"), m.group("unit")) if m.group("n") else (m.group("n2"), m.group("unit2"))
        value = round(float(n) * UNITS.get(unit, ("s", 1.0))[1], 4)
        g.gaps_s.append(value)
        if value in g.durations_s:
            g.durations_s.remove(value)
    spot = _spot(t)
    if spot:
        g.spot_m = spot
        for leg in (abs(spot[0]), abs(spot[1])):  # the legs of a spot are no distance of a step of their own
            if leg in g.distances_m:
                g.distances_m.remove(leg)
    way = PART_WAY.search(plain.lower())
    if way:
        g.part_way = [PART_SHARES.get(re.sub(r"\s+", " ", way.group("share") or ""), 0.5)]
    # a prohibition inside a branch ("if somebody is, stay where you are and beep") holds in that branch only
    always = t  # (only a clause opening with "if", "in case" or "should" starts a branch: no need to split otherwise)
    if re.search(r"\b(?:if|in\s+case|should)\b", plain, re.IGNORECASE):
        parts = clauses(plain)
        labels = branch_labels(parts)
        if any(labels):
            always = _prepare_numbers(" ".join(c for (c, _), b in zip(parts, labels) if not b))
    g.prohibited = sorted(_prohibited(always))
    g.unheard = bool(re.search(r"\b(?:hard\s+of\s+hearing|deaf|can(?:no|')?t\s+hear|cannot\s+hear|wearing\s+(?:ear|head)phones|"
                               r"(?:ear|head)phones\s+on)\b", t))
    g.brief = bool(re.search(r"\b(?:briefly|brief|momentarily|fleeting(?:ly)?)\b", t))
    g.little = bool(re.search(r"\b(?:a\s+(?:little|bit|touch|tad)(?!\s+(?:more|louder|longer|faster))|slightly|"
                              r"a\s+small\s+(?:step|amount|way|distance))\b", t))
    slow, fast = SLOW.search(t), FAST.search(t)
    g.pace = "slow" if slow and not fast else "fast" if fast and not slow else ""
    if TOP_SPEED.search(t):  # "as fast as you can": the top of the step's speed range
        g.pace = "top"
    found = [(m.start(), name) for name, pattern in LIGHT_PATTERNS for m in [re.search(pattern, t)] if m]
    g.light_pattern = min(found)[1] if found else ""
    if robot is not None:
        groups = {s.group for s in robot.skills}
        if "head" in g.prohibited and "head" not in groups:  # a robot that looks with its body
            g.prohibited = sorted(set(g.prohibited) - {"head"} | {"body"})
        g.prohibited = [p for p in g.prohibited if p in groups or (p == TRAVEL and "base" in groups)]
        if "base" in g.prohibited and TRAVEL in g.prohibited:
            g.prohibited.remove(TRAVEL)  # all of the base is ruled out already
    return g


PART_SHARES = {"a third": 0.33, "one third": 0.33, "a quarter": 0.25, "one quarter": 0.25, "two thirds": 0.67,
               "three quarters": 0.75, "most": 0.75}
# "go about halfway towards them", "come a third of the way over", "most of the way to the door" (not "turn halfway
# round": half a turn)
PART_WAY = re.compile(r"\b(?:(?:half\s*-?\s*way|part\s*-?\s*way|half\s+the\s+(?:way|distance)|part\s+of\s+the\s+way)(?!\s+(?:a)?round)|"
                      r"(?P<share>a\s+third|one\s+third|a\s+quarter|one\s+quarter|two\s+thirds|three\s+quarters|most)"
                      r"\s+of\s+the\s+(?:way|distance))\b")
_LEG_UNIT = r"(?:metres?|meters?|m|centimetres?|centimeters?|cm|steps?|paces?)"
_AHEAD = r"(?:in\s+front(?:\s+of\s+(?:you|yourself|the\s+robot))?|ahead(?:\s+of\s+you)?|forwards?|straight\s+on)"
_BEHIND = r"(?:behind(?:\s+you)?|back(?:wards?)?)"
_SIDE = r"(?:(?:to|towards|on)\s+(?:your|the|its)\s+(?P<s{i}>left|right)(?:\s+side)?|(?P<t{i}>left|right)(?:wards)?(?:\s+of\s+you)?)"
_LEG = (r"(?P<n{i}>\d+(?:\.\d+)?)\s+(?P<u{i}>" + _LEG_UNIT + r")\s+(?:(?P<a{i}>" + _AHEAD + r")|(?P<b{i}>" + _BEHIND
        + r")|" + _SIDE + r")")
SPOT = re.compile(r"\b" + _LEG.format(i=1) + r"\s*(?:,\s*)?(?:and|then|,|plus)\s+(?:then\s+)?" + _LEG.format(i=2) + r"\b")


def _spot(t: str) -> list[float]:
    """(ahead, left) in metres when ``t`` names a spot by two legs, one along the heading and one to a side
    ("1 metre in front of you and 1 metre to your right", "50 cm left and 2 m ahead"); [] otherwise."""
    m = SPOT.search(t)
    if m is None:
        return []
    ahead = left = None
    for i in (1, 2):
        value = round(float(m.group(f"n{i}")) * UNITS[m.group(f"u{i}")][1], 4)
        side = m.group(f"s{i}") or m.group(f"t{i}")
        if side:
            if left is not None:
                return []
            left = value if side == "left" else -value
        else:
            if ahead is not None:
                return []
            ahead = value if m.group(f"a{i}") else -value
    return [ahead, left] if ahead is not None and left is not None else []


def _prohibited(t: str) -> set[str]:
    # "stay completely still and quiet for five seconds, then say 'ready'", "wait quietly until they hang up, then
    # remind them", "don't say a word until they have finished": a stillness or a silence with a time or an end of
    # its own is a pause in the behaviour, not a rule for all of it
    # "keep still while they move aside, then carry on past them": still for that while only, a pause in the behaviour
    t = re.sub(r"\b(?:keep|stay|remain|hold|be)\s+(?:perfectly\s+|completely\s+|very\s+)?(?:still|quiet|silent|motionless)\s+"
               r"(?:while|until|till|as)\s+(?:they|he|she|the\s+\w+)\s+[^;.,]*", " , ", t)
    # "while the person is talking, stay perfectly still; once they have finished, nod": a rule for that while only
    t = re.sub(r"\bwhile\s+(?:they|he|she|the\s+\w+(?:\s+\w+){0,4}?)\s+(?:is|are)\s+\w+ing\b[^;.]*?"
               r"(?=;|\.|\bonce\b|\bthen\b|\buntil\b|$)", " , ", t)
    # "let them finish without a word, then wish them luck": silent while they finish, not afterwards
    t = re.sub(r"\b(let\s+(?:them|him|her|the\s+\w+)\s+(?:finish|talk|speak|go\s+on))\s+(?:without\s+(?:saying\s+)?(?:a|any)\s+"
               r"(?:single\s+)?(?:word|sound)s?|in\s+silence|silently|quietly)(?=\s*,?\s*(?:and\s+)?then\b)", r"\1", t)
    t = " , ".join(seg for seg in re.split(r"[,;]|\bthen\b", t) if not (
        re.search(r"\b(?:still|quiet|quietly|silent|silently|silence|motionless)\b|\bwithout\s+(?:saying\s+)?(?:a|any)\s+"
                  r"(?:single\s+)?(?:word|sound)s?\b|"
                  r"\b(?:don't|do\s+not|never|not)\s+(?:\w+\s+){0,3}?(?:say|speak|talk|interrupt|make|move|budge|stir)\b", seg)
        and re.search(r"\bfor\s+(?:at\s+least\s+|about\s+|around\s+|roughly\s+|a\s+good\s+|another\s+|up\s+to\s+|"
                      r"at\s+most\s+|just\s+|a\s+full\s+)?(?:\d+(?:\.\d+)?\s+(?:seconds?|minutes?)|"
                      r"a\s+(?:moment|while|bit|second|minute|couple\s+of\s+seconds|few\s+seconds))\b|"
                      r"\b(?:until|till|yet)\b|\bbefore\s+(?:the|your|they|he|she|you|it)\b|"
                      r"\bwhile\s+(?:they|he|she|the\s+\w+(?:\s+\w+){0,4}?)\s+(?:is|are)\s+\w+ing\b",
                      seg)))
    # "if you can't talk, a happy noise will do": a condition, not a rule; "the person walked off without saying
    # goodbye": what someone else did, not a rule for the robot
    t = re.sub(r"\bif\s+you\s+(?:can't|cannot|can\s+not|aren't\s+able\s+to)\s+\w+", " ", t)
    t = re.sub(r"(?:^|(?<=[.;!?]\s))(?:the|a|an|someone|somebody|he|she|they|your)\b[^.;!?]*?\bwithout\s+\w+ing\b[^,.;!?]*",
               lambda m: re.sub(r"\bwithout\s+\w+ing\b.*$", " ", m.group(0)), t)
    out: set[str] = set()
    words = re.findall(r"[a-z]+(?:'t)?|[.,;:!?]", t.replace("\u2014", ";").replace("\u2013", ";"))  # a dash ends a scope
    for i, w in enumerate(words):
        if w in NEGATIONS or (w == "t" and i and words[i - 1] in ("don", "can", "won")):
            scope = []
            for k, v in enumerate(words[i + 1:i + 8], start=i + 1):
                if v == ",":  # "no sounds, words or lights": a list of what is ruled out goes on after the comma
                    rest = list(itertools.takewhile(lambda x: x not in (".", ",", ";", ":", "!", "?"), words[k + 1:]))
                    if rest and all(x in GROUP_OF or x in ("or", "and", "nor", "any", "no") for x in rest) and \
                            any(x in ("or", "and", "nor") for x in rest):
                        continue
                if v in ("then", "but", "so", "while", ".", ",", ";", ":", "!", "?") or (v == "instead" and w != "instead"):
                    break
                scope.append(v)
            if scope and scope[0] in ("ask", "asking", "tell", "telling", "request", "beg", "order"):
                out.update(GROUP_OF.get(scope[0], ["speech"]))  # "don't ask them to move": no asking; what would be
                continue  # asked ("move") is theirs, not a rule for the robot
            named = {g for v in scope if v in PARTS for g in GROUP_OF[v]}
            if scope and scope[0] in ("turn", "turns", "turning", "rotate", "rotating", "spin", "spinning", "swivel") \
                    and named <= {"base"}:
                continue  # "edge forward without turning your base": no turning, the base still moves
            # "without moving from your spot", "don't budge from where you are": no going anywhere (turning is
            # staying)
            if re.match(r"(?:\w+\s+)?(?:from|off)\s+(?:your|the|this|that|its)\s+(?:spot|place|position|post|mark)\b|"
                        r"(?:\w+\s+)?from\s+where\s+you\s+are\b", " ".join(scope[1:6])) and scope[0] in MOVE_VERBS:
                out.add(TRAVEL)
                continue
            for v in scope:
                groups = GROUP_OF.get(v, [])
                if v in MOVE_VERBS and named:  # "don't move your head": the part named, not the base
                    continue
                out.update(groups)
    if SILENT.search(t) or re.search(r"\b(?:without|no|not|never|don't|can't|cannot)\b[^.;:!?]{0,40}\bmak(?:e|ing)\s+"
                                     r"(?:a\s+|any\s+)?(?:sound|noise)s?\b", t):
        out.update(["speech", "sound"])  # "without lighting up or making a sound": silent
    for m in STILL.finditer(t):
        part = {g for w in re.findall(r"[a-z]+", m.group(0)) if w in PARTS for g in GROUP_OF[w]}
        if part:  # "keep your head still"
            out.update(part)
        else:
            out.add("base")
            if m.group(1):
                out.update(["head", "body"])
    for m in PART_KEPT.finditer(t):  # "keeping your base where it is": that part does not move
        out.update(GROUP_OF.get(m.group("part"), []))
    if HEAD_ONLY.search(t):  # "follow them with your head only": the head moves, the base stays
        out.add("base")
    if STAY_PUT.search(t) and not re.search(r"\b(?:turn|turns|turning|face|facing|rotate|spin|swivel)\b", t):
        out.add(TRAVEL)  # "stay where you are": no going anywhere; turning on the spot to face someone is staying
    # ("keep the red light on ...; once they've finished, switch the light off": a step, not a rule)
    if re.search(r"\bkeep(?:ing)?\b(?:(?!\b(?:switch|turn|then|once|after|when)\b)[^.;!?])*\blights?\s+(?:switched\s+|turned\s+)?off\b|"
                 r"\b(?:keep|stay|remain)(?:ing)?\s+"
                 r"(?:\w+\s+and\s+)?dark\b", t):
        out.add("light")
    if HEAD_KEPT.search(t):  # "head stays level the whole time": the head does not move
        out.add("head")
    for m in PARTS_STILL.finditer(t):  # "keep your head and your base perfectly still": each of them
        out.update(g for part in re.findall(r"head|base|body|wheels|legs|feet", m.group("parts")) for g in GROUP_OF[part])
    for m in OUT_OF_ORDER.finditer(t):  # "your speaker is switched off", "your lights are broken": not to be used
        out.update(OUT_OF_ORDER_PARTS[m.group("part") or m.group("quiet") or "voice"])
    return out


_PART = r"(?:your\s+|the\s+|its\s+)?(?:head|base|body|wheels|legs|feet)"
PARTS_STILL = re.compile(rf"\b(?:keep|keeping|hold|holding)\s+(?P<parts>{_PART}(?:\s*(?:,|and|,\s*and)\s*{_PART})+)\s+"
                         r"(?:perfectly\s+|completely\s+|totally\s+|very\s+)?(?:still|steady|motionless)\b")
HEAD_KEPT = re.compile(r"\bhead\s+(?:stays|remains|staying|remaining|kept|held)\s+(?:perfectly\s+|completely\s+|dead\s+)?"
                       r"(?:level|still|straight|steady|fixed|where\s+it\s+is)\b|\b(?:keep|hold|keeping|holding)\s+(?:your|the|its)\s+"
                       r"head\s+(?:perfectly\s+|dead\s+)?(?:level|straight|steady)\b")
# a part of the robot that does not work: "your speaker is switched off", "the lights are broken", "your wheels are
# stuck", "you've lost your voice" (a light that is off is only dark: it may be switched on)
OUT_OF_ORDER_PARTS = {"speaker": ["speech", "sound"], "speakers": ["speech", "sound"], "voice": ["speech"],
                      "audio": ["speech", "sound"], "light": ["light"], "lights": ["light"], "led": ["light"],
                      "leds": ["light"], "lamp": ["light"], "head": ["head"], "neck": ["head"], "wheels": ["base"],
                      "wheel": ["base"], "base": ["base"], "legs": ["base"], "motors": ["base"]}
_BROKEN = r"broken|bust|busted|dead|not\s+working|out\s+of\s+order|disabled|stuck|jammed|faulty|damaged|failing|gone"
_BE = r"(?:is|are|has\s+been|have\s+been|was|were|seems?\s+to\s+be|got)\s+(?:\w+\s+)?"
OUT_OF_ORDER = re.compile(
    rf"\b(?:your|the|its)\s+(?:\w+\s+)?(?:(?P<quiet>speakers?|audio|voice)\s+{_BE}(?:switched\s+off|turned\s+off|off|muted|"
    rf"{_BROKEN})|(?P<part>lights?|leds?|lamp|head|neck|wheels?|base|legs|motors)\s+{_BE}(?:{_BROKEN}))\b|"
    r"\b(?:you've|you\s+have)\s+lost\s+your\s+voice\b")


__all__ = ["Grounding", "ground"]


# --- binding: stated values into a program's parameters ------------------------------------------------------------

_COUNT_NAMES = re.compile(r"^(?:times|count|n|repeats|reps)$|_(?:times|count)$|^n_|^times_|_times_|^(?:nods|blinks|"
                          r"beeps|waves|flashes|shakes|bows|chimes|spins|turns)$")
_SECONDS_NAMES = re.compile(r"seconds|duration|_s$|^s$|hold|_time$|^time$|length")
_DIST_NAMES = re.compile(r"distance|metres|meters|_m$|^m$")
_ANGLE_NAMES = re.compile(r"angle|degrees|_deg$")
_SECONDS_ARGS = {("set_light", "duration"), ("set_leds", "duration"), ("wait", "seconds")}
_DIST_ARGS = {("move_forward", "distance"), ("walk", "distance")}


def feeds(tree, params: dict) -> dict[str, list[tuple[str, str]]]:
    """For each behaviour parameter, the (callee, argument) pairs it is passed to as is."""
    import ast

    out: dict[str, list[tuple[str, str]]] = {p: [] for p in params}
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name):
            for kw in node.keywords:
                if kw.arg and isinstance(kw.value, ast.Name) and kw.value.id in out:
                    out[kw.value.id].append((node.func.id, kw.arg))
                if kw.arg and isinstance(kw.value, ast.UnaryOp) and isinstance(kw.value.operand, ast.Name) \
                        and kw.value.operand.id in out:
                    out[kw.value.operand.id].append((node.func.id, f"-{kw.arg}"))
    return out


def bind(g: Grounding, tree, defaults: dict, choices: dict[str, list[str]],
         sound_names: list[str]) -> tuple[dict, dict[str, list[str]], list[str]]:
    """The values the instruction states, put into the behaviour's parameters: (fixed values, narrowed choices,
    one line per binding). A parameter is bound when what it feeds (or its name) says what it is and the
    instruction states exactly one value of that kind (colours and words to say go in order)."""
    import math

    fixed: dict = {}
    narrowed: dict[str, list[str]] = {}
    notes: list[str] = []
    uses = feeds(tree, defaults)
    colours, speech = list(g.colours), list(g.speech)
    sides = [d for d in g.directions if d in ("left", "right")]
    sounds = [s for s in g.sounds if s in sound_names]
    colour_params = [p for p in defaults if any(a in ("color", "colour") for _, a in uses[p])
                     or (p in choices and set(choices[p]) >= set(colours or ["red"]) and "color" in p)]
    for i, p in enumerate(colour_params):
        if colours:
            value = colours[i] if i < len(colours) else colours[-1]
            if p not in choices or value in choices[p]:
                fixed[p] = value
        elif g.not_colours and p in choices:  # "any colour except red": the others only (the first, if it was one)
            narrowed[p] = [c for c in choices[p] if c not in g.not_colours]
            if defaults.get(p) in g.not_colours and narrowed[p]:
                fixed[p] = narrowed[p][0]
            notes.append(f"{p}: not {', '.join(g.not_colours)}")
    for p, default in defaults.items():
        if p in fixed:
            continue
        args = uses[p]
        names = {a.lstrip("-") for _, a in args}
        callees = {c for c, _ in args}
        if isinstance(default, str) and ("text" in names or p.endswith("text") or "say" in callees) and speech:
            fixed[p] = speech.pop(0)
        elif isinstance(default, str) and ("sound" in names) and sounds:
            value = sounds.pop(0) if len(sounds) > 1 else sounds[0]
            if p not in choices or value in choices[p]:
                fixed[p] = value
        elif isinstance(default, str) and "pattern" in names | {p.rsplit("_", 1)[-1]} and g.light_pattern and (
                p not in choices or g.light_pattern in choices[p]):
            fixed[p] = g.light_pattern
        elif isinstance(default, str) and ("side" in names | {p} or {"left", "right"} <= set(choices.get(p, ()))) \
                and len(set(sides)) == 1:
            fixed[p] = sides[0]
        elif isinstance(default, int) and not isinstance(default, bool) and (
                _COUNT_NAMES.search(p) or "times" in names):
            action = next((c for c in callees if c in ACTIONS.values()), None) or next(
                (a for a in ACTIONS.values() if a in p), None)
            n = g.count_for(action) if action else None
            if n is None and len(g.counts) == 1:
                n = g.counts[0][1]
            if n is not None:
                fixed[p] = n
        elif isinstance(default, float) and g.gaps_s and len(g.gaps_s) == 1 and re.search(r"gap|interval|pause|between|off_s$", p) \
                and not p.endswith("_m"):
            fixed[p] = float(g.gaps_s[0])  # "three chimes two seconds apart"
        elif isinstance(default, float) and g.clearance_m and re.search(r"clearance|gap|keep|min_dist", p):
            fixed[p] = max(g.clearance_m)  # "never come within a metre of them": the distance kept
        elif isinstance(default, float) and ("brightness" in names or "brightness" in p) and len(g.brightness) == 1:
            fixed[p] = g.brightness[0]
        elif isinstance(default, float) and (names & {"seconds", "duration"} or _SECONDS_NAMES.search(p)) \
                and len(g.durations_s) == 1 and (set(args) & _SECONDS_ARGS or _SECONDS_NAMES.search(p)
                                                 or names & {"seconds"}):
            fixed[p] = float(g.durations_s[0])
        elif isinstance(default, float) and g.part_way and (p == "fraction" or p.endswith("_fraction") or "fraction" in names):
            fixed[p] = g.part_way[0]  # "go about halfway towards them"
        elif isinstance(default, float) and g.spot_m and (names & {"left", "forward", "ahead"} or p in ("left", "forward", "ahead")):
            # "a metre ahead and a metre to your right": each leg of the spot in its own parameter
            fixed[p] = g.spot_m[1] if "left" in names | {p} else g.spot_m[0]
        elif isinstance(default, float) and names & {"left", "forward"} and len(g.distances_m) == 1 and (
                ("left" in names and sides) or ("forward" in names and {"forward", "backward"} & set(g.directions))):
            # translate(forward=..., left=...): the stated distance along the stated direction, the other one 0
            d = float(g.distances_m[0])
            if "left" in names:
                fixed[p] = -d if sides == ["right"] else d
            else:
                fixed[p] = -d if "backward" in g.directions else d
        elif isinstance(default, float) and (set((c, a.lstrip("-")) for c, a in args) & _DIST_ARGS
                                             or names & {"metres", "distance"} or _DIST_NAMES.search(p)) \
                and len(g.distances_m) == 1:
            back = "backward" in g.directions and ("move_forward", "distance") in args or (
                "walk", "distance") in args and "backward" in g.directions
            fixed[p] = -float(g.distances_m[0]) if back else float(g.distances_m[0])
        elif isinstance(default, float) and len(g.angles_deg) == 1 and (
                ("rotate", "angle") in args or names & {"degrees"} or _ANGLE_NAMES.search(p)):
            deg = float(g.angles_deg[0])
            if ("rotate", "angle") in args:
                sign = -1.0 if sides == ["right"] else 1.0
                fixed[p] = round(sign * math.radians(deg), 4)
            else:
                fixed[p] = deg
    for p, value in fixed.items():
        notes.append(f"{p} = {value!r} (stated in the instruction)")
    for p in colour_params:
        if p not in fixed and colours and p in choices:
            narrowed[p] = [c for c in choices[p] if c in colours] or choices[p]
    return fixed, narrowed, notes
