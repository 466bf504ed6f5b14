"""Reading an instruction into clauses: which sentences ask for an action, where one step ends and the next
begins, and which clauses only qualify or constrain another (the patterns genem.pipeline.compose plans with)."""

from __future__ import annotations

import re

# a clause that starts like this describes the situation rather than asking for an action
DESCRIPTIVE = re.compile(r"^(?:[a-z]+'s\s+[a-z]+\s+(?:is|are|was|were|has|had)|[a-z]+\s+(?:is|are|was|were)\s+(?!\w+ed\b)|"
                         r"a|an|the|someone|somebody|some|they|he|she|it|there|this|that|these|those|your|my|"
                         r"we|we're|we've|i|i'm|here's|there's|it's|"
                         r"(?:two|three|four|several|many|a\s+couple\s+of|both|one\s+of)\s+(?:the\s+)?(?:\w+\s+)?"
                         r"(?:people|persons|men|women|children|kids|visitors|guests|friends|students|colleagues|"
                         r"customers|them|us)|"
                         r"his|her|their|people|everyone|nobody|when|if|while|as|you're|you've|you'd|you'll|you\s+(?:are|were|have|cannot|"
                         r"can't|can|need|must|know|see|hear|made|make))\b")
SPLIT = re.compile(r"(?:,\s*(?:and\s+)?(?:then\s+)?|\s+and\s+then\s+|\s+then\s+|\s+before\s+|\s+(?=while\s)|"
                   r"\s+(?=with\s+(?:your|the|its)\s+(?:lights?|leds?|lamp|light\s+strip)\s+(?:\w+ing|on|off|lit|in)\b)|"
                   r"\s+(?=with\s+(?:a|an)\s+(?:(?:steady|soft|gentle|dim|bright|faint|warm|pale|slow|pulsing|flashing)\s+)?"
                   r"(?:(?:red|green|blue|yellow|orange|purple|pink|cyan|white)\s+)(?:glow|light)\b)|"
                   r"\s+after\s+that\s+|\s+followed\s+by\s+|\s*[\u2014\u2013]\s*(?:and\s+)?(?:then\s+)?)", re.IGNORECASE)
SENTENCE = re.compile(r"[.;!?:]+(?:\s+|$)")
# where the situation takes place, opening a sentence ("At school,", "In the pet shop,", "On the hospital ward,")
SETTING = re.compile(r"^(?:at|in|on|inside|outside|during)\s+(?!(?:the\s+)?(?:same|once|turn|end|a\s+row|the\s+end|first|last|"
                     r"spot|place|total|all|between|particular|short|general|return|case|fact)\b)(?:the\s+|a\s+|an\s+|your\s+|my\s+|"
                     r"our\s+)?[\w'-]+(?:\s+[\w'-]+){0,5}\s*,\s*(?=\S)", re.IGNORECASE)
# a clause that starts like this modifies another one ("keeping your lights off", "one second apart")
# words in single quotes, apostrophes inside them kept ('Mind your toes, I'm reversing'); not a quote inside a word
SINGLE_QUOTED = r"(?<![A-Za-z])'(?:[^']|(?<=[A-Za-z])'(?=[A-Za-z]))*'(?![A-Za-z])"

MODIFIER = re.compile(r"^(?:no|not|nothing|none|without|with|keeping|keep\s+\w+\s+off|"
                      r"(?:keep|hold)\s+(?:your\s+)?\w+\s+(?:perfectly\s+|completely\s+)?still|facing|each|every|all|"
                      r"for|in|on|but|so|until|twice|once|(?:just|only|exactly)\s+(?:the\s+)?(?:once|twice)|instead|starting|ending|"
                      r"finish(?:ing)?\s+where|like|"
                      r"as\s+if|as\s+though|just\s+like|at\s+(?:\d|(?:\w+\s+){0,2}?(?:o'clock|noon|midnight)\b)|"
                      r"(?:and\s+)?(?:hold|keep)\s+(?:it|that|this|the\s+(?:pose|position|look))(?:\s+there)?\b|"
                      r"(?:about|around|roughly|some)\s+(?:a|one|\d+|two|three|four|five)\s+(?:\w+\s+)?(?:each|apart)\b|"
                      r"(?:(?:just|only|exactly)\s+)?(?:\d+|one|two|three|four|five|six|seven|eight|nine|ten|half|a)\s+(?:\w+\s+)?"
                      r"(?:apart|each|times|seconds?|metres?|meters?|degrees?|turns?)\b)\b")
# words that only say where a step comes in the order ("First turn green, second yellow, last of all red")
ORDINAL = re.compile(r"^(?:and\s+)?(?:first(?:ly)?|second(?:ly)?|third(?:ly)?|next|last(?:ly)?(?:\s+of\s+all)?|"
                     r"finally|after\s+that|afterwards|to\s+finish|to\s+start(?:\s+with)?|to\s+begin(?:\s+with)?|"
                     r"at\s+the\s+end|in\s+the\s+end|only\s+then|and\s+only\s+then|"
                     r"(?:after|once|when)\s+you(?:'ve|\s+have)\s+(?:done|finished)(?:\s+(?:that|this|it))?)\b[\s,]*",
                     re.IGNORECASE)
# "do that three times in all": the steps so far, repeated
REPEAT_ALL = re.compile(r"^(?:and\s+)?(?:do|repeat)\s+(?:that|this|it|all\s+(?:of\s+)?(?:that|this)|the\s+(?:whole\s+)?"
                        r"(?:thing|sequence|lot))\s+(?P<n>\d+|once|twice|thrice|one|two|three|four|five|six|seven|eight|nine|ten)\b(?:\s+(?:more\s+)?times)?(?:\s+in\s+all|\s+altogether|\s+in\s+total)?",
                        re.IGNORECASE)
# "then do it again", "repeat that", "once more", "and again twice": the steps so far, once more (or more times)
AGAIN = re.compile(r"^(?:and\s+)?(?:then\s+)?(?:(?:do|repeat)\s+(?:that|this|it|them|all\s+(?:of\s+)?(?:that|this)|"
                   r"everything|the\s+(?:whole\s+)?(?:thing|sequence|lot))(?:\s+all)?(?:\s+over)?(?:\s+again)?|again|"
                   r"once\s+more|one\s+more\s+time)(?:\s+(?P<n>once|twice|thrice|\d+|one|two|three|four|five)"
                   r"(?:\s+(?:more\s+)?times?)?(?:\s+more)?)?$", re.IGNORECASE)
# "beep before you set off, then go forward": setting off, said before the clause that says how
SET_OFF = re.compile(r"(?:and\s+)?(?:(?:you\s+)?(?:set\s+off|start\s+(?:off|out|moving|to\s+move)|get\s+going|"
                     r"move\s+off|head\s+off)|you\s+(?:go|leave|start))", re.IGNORECASE)
# "let them know with a quick nod that you've seen them", "show them by waving": the gesture says it, no words
MEANS = re.compile(r"(?:and\s+)?(?:let\s+(?:them|him|her|everyone|the\s+\w+)\s+know|tell\s+(?:them|him|her|everyone|the\s+\w+)|"
                   # ("show her you're following with your light": what it shows, then how)
                   r"show\s+(?:them|him|her|everyone|the\s+\w+)(?:\s+(?:that\s+)?you(?:'re|\s+are|'ve|\s+have)\s+[a-z]+)?|"
                   r"signal(?:\s+to\s+(?:them|him|her))?|answer|reply|respond|"
                   # "answer the wave the moment you see it with a single nod"
                   r"(?:answer|return|acknowledge|respond\s+to|reply\s+to)\s+(?:the|their|his|her|that|this)\s+\w+[^,;]*?)"
                   r"\s+(?:with|by|using)\s+(?P<means>(?:(?:a|an|one|two|your|some)\s+)?(?:\w+\s+){0,2}?\w+)"
                   r"(?P<during>\s+(?:while|whilst|as\s+long\s+as)\s+(?:they|he|she)\b.*)?(?:\s+(?:that|to\s+say|so)\b.*)?$",
                   re.IGNORECASE)
# "greet them with two nods and a green glow", "let them know, with a red light and the sad sound, that you can't
# come": the means named are the steps, in the order said, and what they convey is no step of its own
MEANS_LIST = re.compile(r"(?P<joined>\band\s+)?\b(?:(?:let|make)\s+(?:them|him|her|everyone|the\s+\w+)\s+know|(?:tell|show|greet|welcome|thank|"
                        r"warn|acknowledge|reassure|answer|reply\s+to|respond\s+to|signal\s+to|say\s+(?:hello|hi|goodbye|"
                        r"bye|thanks|thank\s+you|sorry)\s+to)\s+(?:them|him|her|everyone|the\s+\w+)|answer|reply|respond|"
                        r"signal|say\s+(?:hello|hi|goodbye|bye|thanks|sorry))(?:\s+\w+ly)?"
                        r"(?:\s+that(?:\s+(?!with\b|by\b|using\b)[\w']+){1,5}?)?(?:\s*,\s*|\s+)(?:with|by|using)\s+"
                        r"(?P<means>(?:(?!QUOTED)[^,.;:!?])+?\s+and\s+(?:(?!QUOTED)[^,.;:!?])+?)"
                        r"(?:\s*,?\s+(?:that|to\s+say|to\s+show|so\s+that|so)\b[^.;!?]*)?(?=[,.;!?]|$)", re.IGNORECASE)
# "turn left, wait, then turn back": the last turn undone, the same amount the other way
TURN_BACK = re.compile(r"(?:and\s+)?(?:turn|rotate|swivel)\s+(?:back|back\s+again|back\s+(?:a)?round)(?:\s+(?:again|the\s+other\s+way|"
                       r"to\s+(?:the\s+)?(?:front|start|centre|center|where\s+you\s+(?:were|started))))?", re.IGNORECASE)
# a clause that forbids rather than asks ("don't follow them when they go"): the grounding reads it, it is no step
NEGATED = re.compile(r"^(?:and\s+|but\s+)?(?:do\s+not|don't|never|no\s+(?!more\b|longer\b)|avoid(?:ing)?\b|refrain(?:ing)?\s+from|"
                     r"(?:it\s+)?(?:doesn't|does\s+not)\s+matter|never\s+mind|"
                     r"(?:make|use|play|show|give|turn\s+on|switch\s+on)\s+(?:no|not\s+a|none\s+of)\b|say\s+nothing\b)"
                     r"\b(?!\s+forget\b)", re.IGNORECASE)
# the person does something the robot answers ("waves hello at you", "waves to you"): it is answered once done
WAVES_AT_YOU = re.compile(r"\b(?:wav(?:es|ing)|beckons?|beckoning)\b(?:\s+\w+){0,3}?\s+(?:at|to|towards)\s+(?:you|the\s+robot)\b|"
                          r"\bwav(?:es|ing)\s+(?:hello|hi|goodbye|bye)\b", re.IGNORECASE)
# a clause that happens during the step before it ("while glowing green", "keeping your light yellow")
CONCURRENT = re.compile(r"^(?:while|keeping|keep|with|in|glowing|lit|shining)\b")
# a clause that starts like this has lost its verb ("look down, then up at the ceiling"): it takes the verb of
# the clause before it
ELLIPTIC = re.compile(r"^(?:up|down|left|right|forward|back(?!\s+(?:up|off|away|out)\b)|backwards|ahead|around|at|to|into|"
                      r"a|an|the|one|two|three|four|five|another)\b")  # ("back up 40 cm": a verb of its own)
# a clause that only states a constraint, which the grounding already applies to the whole behaviour
CONSTRAINT = re.compile(r"(?:and\s+)?(?:(?:stay|remain|keep|be|stand|sit|staying|remaining|keeping|being|standing|"
                        r"sitting)\s+(?:where\s+you\s+are|put|in\s+(?:your\s+)?place|"
                        r"on\s+the\s+spot|(?:perfectly\s+|completely\s+)?(?:quiet|silent|still|calm|relaxed|dark)"
                        r"(?:\s+and\s+(?:quiet|silent|still|calm|dark))?|(?:exactly|right|just)\s+where\s+you\s+are|"
                        r"(?:behind|at|by)\s+(?:the|your)\s+(?:counter|desk|till|post|station|stand|spot|table)|"
                        r"on\s+your\s+spot)|(?:do\s+not|don't|never)\s+leave\s+(?:your|this|the)\s+(?:spot|place|post|station)|"
                        r"(?:do\s+not|don't|never)\s+(?:move|budge|speak|talk|make\s+a\s+sound)|"
                        r"(?:keep|hold)\s+(?:your\s+)?\w+\s+(?:perfectly\s+|completely\s+)?still|"
                        r"(?:with\s+)?(?:your\s+|the\s+)?(?:base|wheels|legs|feet)\s+(?:still|steady|fixed|planted|stays\s+put)|"
                        # "head stays level the whole time", "keep your head level": the head does not move
                        r"(?:(?:with|and)\s+)?(?:your\s+|the\s+|its\s+)?head\s+(?:stays|remains|staying|remaining|kept|held)\s+"
                        r"(?:perfectly\s+|completely\s+|dead\s+)?(?:level|still|straight|steady|fixed|where\s+it\s+is)|"
                        r"(?:keep|hold|keeping|holding)\s+(?:your\s+|the\s+|its\s+)head\s+(?:perfectly\s+|dead\s+)?(?:level|straight|steady)|"
                        r"(?:keep|leave|have)\s+(?:your\s+|the\s+|all\s+(?:your\s+|the\s+)?)?(?:lights?|light\s+strip|leds?)"
                        r"\s+(?:switched\s+|turned\s+)?(?:off|dark|out))"
                        r"(?:\s+(?:the\s+(?:whole|entire)\s+(?:time|way)|throughout|all\s+along|at\s+all\s+times|"
                        r"all\s+the\s+(?:time|while|way)))?")
# everyday verbs that start a new step after "and" ("welcome them and lead them in")
IMPERATIVE_VERBS = frozenset("""lead guide escort follow come go show give offer bring take make do turn look say tell ask
wave nod wait stop move drive walk spin blink flash play beep glow face approach greet welcome thank apologise apologize
bow shake sit stand lie raise lower point hold stay leave signal warn alert celebrate dance sigh pose watch listen
pretend act express smile back reverse roll head return rotate glance tilt peek check thank congratulate wish
cheer comfort reassure invite let answer reply respond acknowledge dim brighten switch change set crawl creep sneak
tiptoe hop jump bounce wag lean crouch duck stretch wiggle""".split())
# a clause that waits for the person to leave ("as they leave", "once she walks off")
LEAVING = re.compile(r"\b(?:as|when|once|after|while)\s+(?:they|he|she|the\s+\w+)\s+(?:(?:is|are)\s+|(?:has|have)\s+)?"
                     r"(?:leav(?:e|es|ing)|left|go(?:es)?|going|gone|walk(?:s|ing|ed)?\s+(?:away|off)|head(?:s|ing)?\s+off|"
                     r"depart(?:s|ing)?|set(?:s|ting)?\s+off)\b")
# the situation says the person is leaving now ("walks off", "is heading home"): what is said to them, is said as they go
LEAVING_NOW = re.compile(r"\b(?:(?:now|just|already|finally)\s+)?(?:walks?|heads?|goes|go|wanders?|strolls?|drifts?|sets?|"
                         r"(?:is|are)\s+(?:now\s+|just\s+|already\s+)?"
                         r"(?:walking|heading|going|wandering|strolling|drifting)|starts?\s+(?:walking|to\s+walk))\s+"
                         r"(?:off|away|home|out)\b|"
                         r"\b(?:is|are)\s+(?:now\s+|just\s+)?leaving\b",
                         re.IGNORECASE)
# a time clause that waits on the person's words ("only when they ask whether you got it", "once she has finished")
# the opening of a time clause about the person: "only when they have", "once she's", "after the visitor"
_WHEN_PERSON = r"^(?:and\s+)?(?:only\s+)?(?:when|once|after|as\s+soon\s+as{until})\s+(?:they|he|she|the\s+\w+)(?:'ve|'s)?\s+" \
               r"(?:(?:have|has|had)\s+)?"
WHEN_THEY = re.compile(_WHEN_PERSON.format(until="|until") + r"(?:completely\s+|fully\s+|really\s+|finally\s+)?"
                       r"(?:(?P<ask>ask(?:s|ed)?)|finish(?:es|ed)?|(?:are|is)\s+(?:done|finished)|done|stop(?:s|ped)?\s+(?:talking|speaking|explaining)|"
                       r"hung\s+up|hangs?\s+up|(?:got|gotten|gets?)\s+off\s+the\s+(?:phone|call)|end(?:s|ed)?\s+(?:the|their|his|her)\s+call)\b",
                       re.IGNORECASE)
# a stillness or silence for a while ("stay silent and don't move a thing", "keep perfectly still")
STILLNESS = re.compile(r"\b(?:still|motionless|(?:don't|do\s+not|never)\s+(?:move|budge|stir)|freeze|frozen)\b", re.IGNORECASE)
# "once they've gone past, chime": wait until they have passed; "when the person stops in front of you": until
# they have arrived
WHEN_PASSED = re.compile(_WHEN_PERSON.format(until="") + r"(?:gone|walked|passed|got|gotten|crossed|moved)\s*"
                         r"(?:past|by|through)?\b", re.IGNORECASE)
WHEN_ARRIVED = re.compile(r"^(?:and\s+)?(?:only\s+)?(?:when|once|as\s+soon\s+as)\s+(?:they|he|she|the\s+\w+(?:\s+\w+){0,4}?)\s+"
                          r"(?:(?:have|has)\s+)?(?:stops?|stopped|arrives?|arrived|reach(?:es)?|reached|gets?\s+(?:to|close)|"
                          r"comes?\s+(?:up|close|near)|(?:is|are)\s+(?:close|near|here|in\s+front))\b", re.IGNORECASE)
# "just stay as you are", "ignore them", "do nothing": the step is to carry on doing nothing
IDLE = re.compile(r"(?:and\s+)?(?:just\s+)?(?:(?:stay|remain|keep)\s+(?:just\s+)?as\s+you\s+(?:are|were)|do\s+nothing|"
                  r"ignore\s+(?:them|him|her|it|the\s+\w+)|carry\s+on(?:\s+as\s+you\s+were)?|(?:don't|do\s+not)\s+react)",
                  re.IGNORECASE)
# "sit down and stay sitting for ten seconds": the pose before, held
STAY_POSED = re.compile(r"(?:and\s+)?(?:stay|remain|keep)\s+(?:sitting|seated|lying(?:\s+down)?|down|crouched|crouching|standing|"
                        r"there|like\s+that|in\s+that\s+(?:pose|position))\b", re.IGNORECASE)
# the person comes up to the robot ("a courier walks up and stops in front of you"): it waits until they are there
ARRIVING = re.compile(r"\b(?:walks?|comes?|runs?|hurries|heads?|wanders?)\s+(?:up|over)\b|\bapproach(?:es|ing)\b|"
                      r"\bstops?\s+in\s+front\s+of\s+you\b|\bcomes?\s+(?:up\s+)?to\s+you\b", re.IGNORECASE)
# "go over and stop in front of them": where the approach ends, no step of its own
STOP_AT = re.compile(r"(?:and\s+)?(?:stop|halt|come\s+to\s+a\s+(?:stop|halt))\s+(?:right\s+)?(?:in\s+front\s+of|near|next\s+to|"
                     r"close\s+to|by|beside|a\s+\w+\s+\w+\s+from)\s+(?:them|him|her|the\s+\w+)|"
                     r"(?:and\s+)?stop\s+(?:once|when|as\s+soon\s+as)\s+(?:they|he|she)\s+(?:do|does|stop|stops)|"
                     # "stop about a metre short (of them)": where the approach ends
                     r"(?:and\s+)?(?:stop|halt)\s+(?:about\s+|around\s+|roughly\s+|some\s+)?(?:a|an|one|half\s+a|\d+(?:\.\d+)?|"
                     r"two)\s+(?:\w+\s+)?(?:metres?|meters?|m|cm|centimetres?|steps?)\s+(?:short|away|back)"
                     r"(?:\s+of\s+(?:them|him|her|the\s+\w+))?", re.IGNORECASE)
# "flash green once with every nod": one of this with each of the step before
WITH_EACH = re.compile(r"\b(?:with|after|on|at|for|at\s+the\s+end\s+of|by\s+the\s+end\s+of)\s+(?:every|each)\s+(?:single\s+)?(?P<what>[a-z]+?)(?:s)?\b", re.IGNORECASE)
# "with a beep in between each turn", "a pause between the nods": one of this between the repeats of the step before
BETWEEN_EACH = re.compile(r"\b(?:in\s+)?between\s+(?:each|every|all|the|your|those|these)\s+(?:of\s+(?:the|those|these|your)\s+)?"
                          r"(?:single\s+)?(?P<what>[a-z]+?)(?:e?s)?\b|\b(?:in\s+)?between\s+(?:them|each\s+one|each|every\s+one)\b|"
                          r"\bin\s+between\b", re.IGNORECASE)
# "play a chime each time you stop", "every time you finish one", "after each one": after every repeat of the step before
EACH_TIME = re.compile(r"\b(?:each|every)\s+time\s+(?:you|it)\s+(?:stop|finish|arrive|get\s+there|end|halt|"
                       r"(?:reach|get\s+to|arrive\s+at|come\s+to)\s+(?:a|the|each|one)\s+\w+|"
                       r"(?:come\s+to\s+a\s+)?(?:stop|halt)|are\s+done|do\s+(?:it|one|that)|complete\s+(?:one|it))(?:s)?"
                       r"(?:\s+(?:one|it|moving|turning))?\b|\b(?:after|following)\s+each\s+(?:one|of\s+them)\b", re.IGNORECASE)
# "a chime after each step", "one after each": words that stand for whatever the step before is
EACH_GENERIC = frozenset({"step", "one", "move", "movement", "repeat", "go", "stage", "part", "time", "bit", "number", "word",
                          "name", "colour", "color", "line", "phrase", "count"})
# "turn 120 degrees in two equal steps": the amount, split into that many repeats
IN_STEPS = re.compile(r",?\s*\bin\s+(?P<n>two|three|four|five|six|\d+)\s+(?:(?:equal|even|same-sized|separate|smaller)\s+)?"
                      r"(?:steps|stages|parts|goes|moves|bits|increments|chunks)\b", re.IGNORECASE)
# ", with a chime after each step": a step of its own, after each repeat of the one it follows
# ("count to three with a red flash for every number": "with" says it without the comma)
COMPANION_TAIL = re.compile(r"(?:,\s*(?:and\s+)?(?:with\s+)?|\s+with\s+)(?P<tail>(?:a|an|one)\s+(?:\w+\s+)?\w+\s+"
                            r"(?:after|between|in\s+between|with|on|for)"
                            r"\s+(?:each|every)\s+\w+)\s*$", re.IGNORECASE)
# "then do exactly the same in the opposite direction", "and the same again the other way": the step before, mirrored
MIRRORED = re.compile(r"^(?:and\s+|then\s+)*(?:(?:do|repeat|make)\s+)?(?:it|that|this|(?:exactly\s+)?the\s+same(?:\s+(?:thing|again))?)?\s*"
                      r"(?:again\s+)?(?:but\s+)?(?:in\s+)?(?:the\s+)?(?:opposite|other|reverse)\s+(?:direction|way)(?:\s+(?:round|around))?$|"
                      r"^(?:and\s+|then\s+)*(?:do|repeat)\s+(?:it|that|the\s+same)\s+in\s+reverse$", re.IGNORECASE)
OPPOSITE = {"left": "right", "right": "left", "forward": "backward", "backward": "forward", "up": "down", "down": "up"}
# "the door is on your right": where a thing of the situation is, for "end up facing the door"
THING_SIDE = r"\b{thing}s?\s+(?:is|are|'s)\s+(?:(?:just|right|over)\s+)?(?:on|to)\s+(?:your|the)\s+(?P<side>left|right)\b"
FACE_THING = re.compile(r"^(?:and\s+|then\s+)*(?:end\s+(?:up\s+)?|finish\s+(?:up\s+)?)?(?:fac(?:e|ing)|turn(?:ing)?\s+(?:to\s+face|to(?:wards)?|toward))"
                        r"\s+(?:the|your)\s+(?P<thing>[a-z]+)$", re.IGNORECASE)
# "do three quarter turns, one after another": the repeats follow each other, no step of their own
IN_A_ROW = re.compile(r",?\s*\b(?:one\s+after\s+(?:the\s+)?(?:another|other)|in\s+a\s+row|back\s+to\s+back|in\s+succession|"
                      r"consecutively)\b,?", re.IGNORECASE)
# "drive forward until you are one metre from the person": going up to them, to that distance
UNTIL_NEAR = re.compile(r"\b(?:until|till)\s+you(?:'re|\s+are)\s+(?:(?:about\s+|only\s+)?\S+\s+\S+\s+(?:away\s+)?from|"
                        r"(?:close|near|next)\s+to|near|beside|in\s+front\s+of|right\s+by)\s+"
                        r"(?:them|him|her|the\s+\w+)", re.IGNORECASE)
# a clause that says the robot passes someone ("as you go past"): it gets past them first
PASSING = re.compile(r"\b(?:as|when|while|once)\s+you\s+(?:(?:go|get|walk|drive|move|squeeze|head)\s+(?:past|by|through)|"
                     r"pass(?:\s+by)?)(?:\s+(?:them|him|her))?\b")
# a clause that only says that the next one happens at the same time as the one before
SAME_TIME = re.compile(r"(?:and\s+)?(?:at\s+the\s+same\s+time|simultaneously|meanwhile|all\s+the\s+while)(?:\s+as\s+well)?")
# a clause whose subject is someone else ("they get too far away")
OTHER_SUBJECT = re.compile(r"(?:they|he|she|it|there|someone|somebody|everyone|people|the\s+person)\s+(?!QUOTED)\w+")
# a clause that asks for a response without saying which ("respond", "react to them", "answer them")
RESPOND = re.compile(r"(?:\w+ly\s+)?(?:respond|react|reply|answer|acknowledge|reciprocate|return\s+the\s+gesture)\b"
                     r"(?:\s+(?:to\s+)?(?:them|him|her|it|this|that|the\s+\w+))?(?!\s+(?:with|by|saying|yes|no)\b)")
# a clause that only says to stop or pause for a moment
PAUSE = re.compile(r"(?:and\s+)?(?:stop|halt|pause|freeze|wait|hold\s+on|stop\s+there|come\s+to\s+a\s+stop|"
                   r"stop\s+(?:whatever|what)\s+you\s+are\s+doing|stop\s+everything)(?:\s+(?:for\s+)?"
                   r"(?:a\s+(?:moment|second|beat|bit|little)|briefly|\d+(?:\.\d+)?\s+seconds?|(?:one|two|three|four|five|"
                   r"a\s+few|a\s+couple\s+of)\s+seconds?))?(?:\s+there)?")
# the instruction says someone is talking to the robot
TALKING = re.compile(r"\b(?:talk(?:s|ing)?|(?<!chit-)(?<!chit\s)chat(?:s|ting)?|tell(?:s|ing)\s+you|speak(?:s|ing)\s+to\s+you|"
                     r"calls?\s+(?:you|out\s+to\s+you|to\s+you)|ask(?:s|ing)\s+you|says?\s+to\s+you|on\s+the\s+phone|"
                     r"phone\s+call|"
                     r"explain(?:s|ing)|teach(?:es|ing)\s+you|telling)\b", re.IGNORECASE)
# phrasal verbs whose particle would name the wrong motif
PHRASAL = [(r"\bback\s+to\s+(?:where\s+you\s+(?:were|started|began|came\s+from)|(?:the\s+|your\s+)?(?:start|starting\s+"
            r"(?:point|spot|place)|spot\s+you\s+started))\b", "return to start"),
           (r"\b(?:switch|turn|put)\s+(?:(?:your|the)\s+(?:lights?|leds?|lamp)\s+on|on\s+(?:your|the)\s+(?:lights?|leds?|lamp))\b",
            "glow light"),
           (r"\b(?:switch|turn|put)\s+(?:(?:your|the)\s+(?:lights?|leds?|lamp)\s+off|off\s+(?:your|the)\s+(?:lights?|leds?|lamp))\b",
            "lights off"),
           (r"\b(?:go|come|walk|drive|head|move|roll)\s+over(?:\s+there)?\b(?!\s+to\b)", "approach the person"),
           (r"\bcheer\s+(?:them|him|her|everyone|\w+)\s+up\b", "comfort encourage"),
           (r"\bhang(?:s)?\s+up\b", "finish talking"),
           (r"\bnod\s+along\b", "listen and nod"),
           (r"\b(?:lower|drop)\s+(?:your\s+)?body\b", "crouch low"),
           (r"\bimpatien(?:ce|tly)\b", "impatient"),  # "show a bit of impatience"
           (r"\bdanc(?:e|es|ing)\b", "dance wiggle celebrate"),  # "dance for them for a few seconds"
           (r"\b(?:go|carry|move|roll|walk|head)\s+on\s+(?:by|past)\b|\bgo\s+(?:by|past)\s+(?:them|him|her)\b", "get past"),
           # "greet them as they pass": the greeting, while they go by (no waiting for them to pass)
           (r"\s+as\s+(?:they|he|she)\s+(?:pass(?:\s+by)?|go\s+(?:by|past)|walk\s+(?:by|past)|stroll\s+(?:by|past))\b", " "),
           (r"\bcheer(?:s|ing)?\b(?!\s+(?:\w+\s+)?up\b)", "celebrate cheer happy"),  # "cheer with them" (not "cheer them up")
           # "show them a little sympathy": comfort them
           (r"\b(?:sympath\w*|consol(?:e|es|ing)|condolences?|compassion)\b", "comfort"),
           # "let them see you've understood": a nod that says so, not letting them pass
           (r"\b(?:let|show)\s+(?:them|him|her|the\s+\w+)\s+(?:see|know)\s+(?:that\s+)?you(?:'ve|\s+have)?\s+(?:understood|got\s+it|"
            r"heard(?:\s+them)?|seen\s+them|noticed(?:\s+them)?|understand)\b", "nod acknowledge"),
           # "turn it down politely": decline (the head shakes no), not a turn downwards
           (r"\bturn(?:s|ing)?\s+(?:it|that|this|them|the\s+\w+|their\s+\w+|the\s+offer)\s+down\b|\bdecline\b|\brefuse\b",
            "decline refuse shake head no"),
           # "get low", "make yourself small": lower oneself (a crouch, a bowed head), not a look or a light
           (r"\b(?:get|go|stay|keep)\s+(?:down\s+)?low\b|\bmake\s+yourself\s+(?:small|smaller|little|tiny)\b|"
            r"\b(?:hunker|duck)\s+down\b", "crouch low droop"),

           (r"\bhead(?:s|ing)?\s+(?:off|out|away|home|elsewhere)\b", "leave"),
           (r"\bhead(?:s|ing)?\s+(?:over\s+)?(?:to|towards|for)\b", "go to"),
           (r"\b(?:wave|waves|nod|nods|smile|smiles|wink|winks)\s+back\b", lambda m: m.group(0).split()[0] + " hello"),
           (r"\b(stand|sit|get|perk|look|wake|cheer|straighten|power|light|start)\s+back\s+up\b", r"\1 up"),
           (r"\bget(?:s|ting)?\s+up\b", "stand up"),  # on its feet again (the quadruped stands)
           (r"\b(?:head|go|walk|drive|turn)\s+(?:round\s+and\s+(?:head|go|walk|drive)\s+)?back\s+the\s+way\s+you\s+came\b",
            "leave turn around go away"),
           (r"\blisten(?:s|ing)?\s*(?:carefully\s+|closely\s+|quietly\s+|attentively\s+)?(?:,\s*)?(?:while\s+|as\s+)?(?:they|he|she)\s+\w+",
            "let them finish talking"),
           (r"^\s*(?:and\s+)?listen(?:\s+(?:carefully|closely|quietly|attentively|politely))?\s*$", "let them finish talking"),
           (r"\b(?:drive|walk|go|move|roll|trot|travel)\s+(?:round\s+|around\s+)?in\s+a\s+(?:full\s+|big\s+|small\s+)?circle\b",
            "drive circle"),
           (r"\b(?:in\s+)?a\s+figure\s+(?:of\s+)?(?:eight|8)\b", "drive figure eight"),
           (r"\b(?:drive|walk|go|move|roll|trot|travel)\s+(?:round\s+|around\s+)?in\s+a\s+square\b", "drive square"),
           (r"\bon\s+(?:all\s+)?(?:four|4)\s+(?:legs|feet|paws)\b", "stand"),
           (r"\bhear\s+(?:them|him|her|the\s+\w+)\s+out\b", "let them finish talking"),
           (r"\b(?:come|comes|coming)\s+out\s+of\s+(?:sleep|standby|rest)(?:\s+mode)?\b|"
            r"\b(?:exit|leave|leaves|leaving)\s+(?:sleep|standby)(?:\s+mode)?\b", "wake up"),
           (r"\b(?:make|find|squeeze|edge|work)\s+(?:your|its)\s+way\s+(?:past|by|through|round|around)\b", "get past"),
           (r"\bback\s+up\b", "reverse drive backward"), (r"\bback\s+off\b", "back away"),
           (r"\b(?:go|goes|going|turn|fall)\s+dark\b", "lights off"),
           (r"\b(?:come|get|move|go|edge|creep)\s+(?:a\s+(?:bit|little)\s+)?closer\b(?!\s+to\s+(?:the|a)\s+(?!person)\w+)",
            "approach the person"),
           # "call after them", "shout out to her": a call they hear
           (r"\b(?:call|shout|yell|holler)(?:s|ing)?\s+(?:out\s+)?(?:after|to)\s+(?=them|him|her|the\b)", "call out say get attention "),
           (r"\b(?:get|getting|gets)\s+up\b", "wake up stand up"),
           (r"\blet\s+(?:them|him|her|the\s+\w+)\s+(?:cross|pass|go\s+by|go\s+past|through|go(?!\s+(?:of|first)\b))\b",
            "let them pass"),
           (r"\blook\s+over\s+(?:to\s+)?", "glance "), (r"\blet\s+(?:them|him|her|everyone|people|the\s+\w+)\s+know\b", "tell get attention"),
           (r"\b(light|lights|glow|shine)\s+up\b", r"\1 glow"), (r"\bsettle\s+down\b", "settle"),
           (r"\bcalm\s+down\b", "calm"), (r"\bsee\s+(?:them|him|her|\w+)\s+off\b", "say goodbye farewell"),
           (r"\breturn\s+(?:the|their|his|her)\s+(?:greeting|wave|hello|hi)\b", "greet hello back"),
           (r"\bbob\s+(?:your\s+|its\s+|the\s+)?head\b", "nod"), (r"\bpeek\b", "glance"),
           (r"\btilt\s+(?:your\s+|its\s+|the\s+)?head\b", "tilt head curious"),
           (r"\b(?:scoot|shift|slide|shuffle|step)\s+(?:over|across|sideways|aside)\b", "sidestep sideways"),
           (r"\blook\s+away\b", "look away avert aside"), (r"\b(?:lower|drop|hang)\s+(?:your\s+)?head\b", "look down droop"),
           (r"\b(?:raise|lift)\s+(?:your\s+)?head\b", "look up"),
           (r"\bturn\s+(?:your\s+)?head\b", "glance look head"),
           (r"\blook\s+at\s+(?:me|them|him|her|the\s+(?:person|man|woman|child|visitor|guest))\b", "watch the person"),
           (r"\blook\s+(?:them|him|her|the\s+\w+)\s+(?:straight\s+)?in\s+the\s+eyes?\b|\bmake\s+eye\s+contact\b|"
            r"\b(?:follow|track)\s+(?:them|him|her|the\s+\w+)\s+with\s+(?:your|its)\s+(?:eyes|gaze|head)\b",
            "watch the person"),
           (r"\b(?:go|come|walk|drive|head|move|roll)\s+(?:over\s+|up\s+)?(?:to|behind|towards)\s+(?:them|him|her|the\s+(?:\w+\s+)?"
            r"(?:person|man|woman|child|visitor|guest|people))\b", "approach the person")]

# "one slow," "a quick,": a determiner and a manner word whose noun comes after the comma
_OPEN_ADJECTIVE = re.compile(r"\b(?:a|an|one|two|three|four|five|single|some|few)\s+(?:slow|quick|short|long|gentle|soft|small|big|"
                             r"deep|low|little|tiny|warm|firm|friendly|brief|happy|sad|calm|proper|polite|cheerful|bright|"
                             r"dim|faint|steady|reassuring|respectful|clear|loud|quiet|slight|careful|graceful|tender|"
                             r"sharp|lively|light|heavy|broad|wide|sweet|kind|encouraging|sympathetic)$", re.IGNORECASE)


def clauses(instruction: str) -> list[tuple[str, bool]]:
    """The instruction's clauses, in order, quoted words kept whole, each with whether its sentence asks for
    an action (a sentence that opens by describing the situation does not)."""
    protected = []

    def keep(m: re.Match) -> str:
        protected.append(m.group(0))
        return f"QUOTED{len(protected) - 1}X"

    text = re.sub(r'"[^"]*"|\u201c[^\u201d]*\u201d|' + SINGLE_QUOTED, keep, instruction)
    # "return the greeting the formal way: with a bow, not a wave": the means after a colon is the step
    text = re.sub(r":\s+with\s+(?=(?:a|an|one|two|three|a\s+single|a\s+couple\s+of)\s+[a-z]+(?:\s+[a-z]+)?\s*(?:[,.;!?]|$))",
                  ": give ", text, flags=re.IGNORECASE)
    # "Three times over: beep, then nod" (or "Three times over, ..."): the steps after it, done that many times
    text = re.sub(r"(^|[.;!?]\s+)(?:(?P<n>\d+|two|three|four|five|six|seven|eight|nine|ten)\s+times|(?P<n2>twice|thrice))"
                  r"(?:(?:\s+over|\s+in\s+a\s+row|\s+in\s+all|\s+in\s+total)?\s*:|(?:\s+over|\s+in\s+a\s+row|\s+in\s+all|"
                  r"\s+in\s+total)\s*,)\s+(?P<rest>[^.;!?]+)",
                  lambda m: f"{m.group(1)}{m.group('rest')}, and do all of that "
                            f"{m.group('n') + ' times' if m.group('n') else m.group('n2')} in all", text,
                  flags=re.IGNORECASE)
    # "Count down with sounds: three beeps, then a chime": a heading that the steps after its colon spell out
    text = re.sub(r"(^|[.;!?]\s+)([^.;!?:]+):\s+(?=(?:\d|a\b|an\b|the\b|one\b|two\b|three\b|four\b|five\b|six\b|"
                  r"some\b|several\b|first\b))",
                  # (kept when the list after it has lost its verb: "have a look around: first to your left, ...")
                  # ("Cheer with them: the happy sound three times, and a spin": the list, its verb light)
                  lambda m: m.group(1) + ("do " if re.match(r"the\b", text[m.end():], re.IGNORECASE) else "")
                  if _short_heading(m.group(2)) and not re.match(
                      r"first\s+(?:to|up|down|left|right|at|towards)\b", text[m.end():], re.IGNORECASE)
                  else f"{m.group(1)}{m.group(2)}, ",
                  text, flags=re.IGNORECASE)
    # "say goodnight as your light slowly dims": the light's change is a step of its own, at the same time
    text = re.sub(r",?\s+as\s+(?=(?:your|its|the)\s+(?:\w+\s+){0,2}?(?:light|lights|leds?)\s+(?:\w+ly\s+)?"
                  r"(?:dims|fades|goes\s+out|goes\s+dark)\b)", ", while ", text, flags=re.IGNORECASE)
    # "Say this: 'hello'": the words after the colon are what the clause before it says
    text = re.sub(r":\s+(?=QUOTED\d+X)", " ", text)
    # "Show that you are excited: wiggle and flash green": a heading whose colon is followed by orders
    text = re.sub(r"(^|[.;!?]\s+)[^.;!?:]+:\s+(?=(?!QUOTED)[A-Za-z])",
                  lambda m: m.group(1) if imperative(text[m.end():]) and (
                      not NEGATED.match(text[m.end():]) or DO_INSTEAD.match(text[m.end():]))
                  and _short_heading(m.group(0)) else m.group(0),
                  text)
    # "beep twice as you drive forward": "as you" + a motion (not "as you go past") is "while"
    text = re.sub(r"\s+as\s+you\s+(?=(?:drive|walk|move|turn|spin|roll|go|head|back|nod|look|step)\b(?!\s+(?:past|by|through)\b))",
                  " while you ", text, flags=re.IGNORECASE)
    # "You need to get past": an obligation is an order
    text = re.sub(r"(^|[.;!?:]\s+)you\s+(?:need|have|must|should|ought|are\s+(?:asked|supposed))\s+(?:to\s+)?",
                  lambda m: m.group(1), text, flags=re.IGNORECASE)
    # "I'd like you to nod", "Could you please nod?", "Please nod": a polite request is an order too
    text = re.sub(r"(^|[.;!?:]\s+)(?:(?:i'd|i\s+would)\s+like\s+you\s+to|i\s+want\s+you\s+to|(?:could|can|would|will)"
                  r"\s+you(?:\s+please)?|please)\s+", lambda m: m.group(1), text, flags=re.IGNORECASE)
    text = re.sub(r"\b(?:and\s+)?only\s+(?:then|after\s+that|afterwards|after\s+this)\b", "then", text,
                  flags=re.IGNORECASE)  # "..., and only then flash", "and only after that ask them"
    # "spin with your light red, only while you spin": how long the light lasts (the composer reads it), no step
    text = re.sub(r"\s*(?:,|[\u2014\u2013]|\s-)?\s*\bonly\s+(?:while|as\s+long\s+as|during|when)\s+you(?:'re|\s+are)?\s+\w+"
                  r"(?:\s+(?:round|around|about|on\s+the\s+spot))?(?=\s*[.,;!?]|$)", "", text, flags=re.IGNORECASE)
    text = MEANS_LIST.sub(_means_steps, text)
    # "spin round and finish with 'Ta-da!'", "start by saying 'hi'": the words, said
    text = re.sub(r"\b(?:finish|end|close|wrap\s+up|start|begin|open|sign\s+off)(?:\s+(?:off|up))?\s+(?:with|by\s+saying)\s+"
                  r"(?=QUOTED\d+X)", "say ", text, flags=re.IGNORECASE)
    # "nod twice and finish with a chime", "start off with a beep": the chime, the beep
    text = re.sub(r"\b(?:finish|end|close|wrap\s+up|start|begin|open)(?:\s+(?:off|up))?\s+(?:with|by)\s+(?=(?:a|an|the|one|two|"
                  r"three|your|some)\b|[a-z]+ing\b)", "give ", text, flags=re.IGNORECASE)
    text = re.sub(r"\bgive\s+([a-z]+ing)\b", lambda m: _from_gerund(m.group(1).lower()), text)
    out = []
    for sentence in SENTENCE.split(text):
        sentence = SETTING.sub("", sentence.strip())  # "At school, a pupil stops ...": where it happens is no step
        # "stay silent and don't move a thing until they've hung up": the stillness, then the wait it lasts for
        sentence = re.sub(r"^((?:(?:stay|keep|remain|be)\s+\w+\s+(?:and\s+)?)?(?:don't|do\s+not|never)\s+(?:move|budge|stir)\b[^,;]*?|"
                          r"(?:stay|keep|remain|be)\s+(?:perfectly\s+|completely\s+)?(?:still|silent|quiet)(?:\s+and\s+\w+)?)"
                          r"\s+(?=(?:until|till)\s+(?:they|he|she|the\s+\w+)\b)", r"\1, ", sentence.strip(), flags=re.IGNORECASE)
        parts = [p.strip(" ,.") for p in SPLIT.split(sentence) if p and p.strip(" ,.")]
        if not parts:
            continue
        for i in range(len(parts) - 2, -1, -1):  # "give one slow, reassuring nod": a list of adjectives, one step
            if _OPEN_ADJECTIVE.search(parts[i]) and re.match(r"[a-z]", parts[i + 1]):
                parts[i:i + 2] = [f"{parts[i]}, {parts[i + 1]}"]
        for i in range(len(parts) - 1, 0, -1):  # "Ask them, in a friendly way, whether they need directions"
            asking = [j for j in range(i) if re.match(r"(?:\w+ly\s+)?(?:ask|tell|find\s+out|check)\b", parts[j],
                                                       re.IGNORECASE)]
            if asking and i < len(parts) and re.match(r"(?:whether|if\s+(?:they|he|she|you)|what|where|how|why|"
                                                     r"when\s+(?:they|he|she)\s+(?:will|would|can))\b", parts[i],
                                                     re.IGNORECASE):
                j = asking[-1]
                parts[j:i + 1] = [", ".join(parts[j:i + 1])]
        # "When they ask, repeat it back": a sentence that opens with a time clause asks for its main clause
        opening = bool(re.match(r"(?:when|whenever|once(?!\s+more\b)|after|as\s+soon\s+as|before|until|if|the\s+moment|"
                                r"(?:as|while)\s+(?:they|he|she|someone|somebody|everyone|people|the\s+\w+)\b)\b",
                                parts[0].lower()))
        mine = re.match(r"(?:once|after|as\s+soon\s+as)\s+you(?:'ve|\s+have)?\s+", parts[0], re.IGNORECASE)
        if opening and mine and len(parts) > 1:  # "Once you have turned left, beep": the robot's own first step
            parts[0], opening = parts[0][mine.end():], False
        gerund = re.match(r"(?:after|once)\s+(?P<verb>[a-z]+ing)\b", parts[0], re.IGNORECASE)
        if opening and gerund and len(parts) > 1:  # "After nodding, glow blue": the nod first
            parts[0] = _from_gerund(gerund.group("verb")) + parts[0][gerund.end():]
            opening = False
        later = re.match(r"before\s+you\s+", parts[0], re.IGNORECASE)
        if opening and later and len(parts) > 1:  # "Before you turn around, beep twice": the beeps first
            rest = parts[0][later.end():]
            # "Before you set off, flash blue, then go over": the going is said after
            parts = parts[1:] + ([] if SET_OFF.fullmatch(rest.strip(" ,")) else [rest])
            opening = False
        during = re.match(r"(?:while|at\s+the\s+same\s+time\s+as|just\s+as|even\s+as)\s+you(?:'re|\s+are)?\s+(?=[a-z])",
                          parts[0], re.IGNORECASE)
        if during and len(parts) > 1 and imperative(parts[1]):
            # "While you turn round, keep your light yellow": the step said next, with the turn alongside it
            parts = [parts[1], f"while you {parts[0][during.end():]}", *parts[2:]]
        doing = re.match(r"(?:while|whilst)\s+(?:still\s+)?(?=[a-z]+ing\b)", parts[0], re.IGNORECASE)
        if doing and len(parts) > 1 and imperative(parts[1]):
            # "While looking to your left, beep twice": the same, said with the robot's own participle
            parts = [parts[1], f"while {parts[0][doing.end():]}", *parts[2:]]
        wait = re.match(r"(?:after|in)\s+(?P<time>(?:\d+(?:\.\d+)?|a|one|two|three|four|five|six|ten|a\s+few|a\s+couple\s+of)"
                        r"\s+(?:more\s+)?(?:seconds?|minutes?))$", parts[0], re.IGNORECASE)
        if opening and wait and len(parts) > 1:  # "After three seconds, turn it off": a wait, then the step
            parts[0], opening = f"wait {wait.group('time')}", False
        acting = imperative(parts[1]) if opening and len(parts) > 1 else imperative(parts[0])
        # "You're not allowed to sign for it, so shake your head": the order after "so" in a sentence that
        # describes the situation
        since = 0
        if not acting:
            for i in range(1, len(parts)):
                so = re.match(r"(?:and\s+)?so\s+(?!that\b|much\b|many\b|far\b|long\b)", parts[i], re.IGNORECASE)
                if so and imperative(parts[i][so.end():]):
                    parts[i], since, acting = parts[i][so.end():], i, True
                    break
        # "let them know before they get too far away": a later part with a subject of its own describes
        out += [(re.sub(r"QUOTED(\d+)X", lambda m: protected[int(m.group(1))], p),
                 acting and i >= since and not (opening and i == 0) and not (i > 0 and OTHER_SUBJECT.match(p.lower())))
                for i, p in enumerate(parts)]
    return out


def _means_steps(m: re.Match) -> str:
    """'greet them with two nods and a green glow' -> 'two nods, then a green glow' ('by nodding and flashing
    green' -> 'nod, then flash green')."""
    items = [i.strip() for i in re.split(r"\s*,\s*|\s+and\s+", m.group("means")) if i.strip()]
    steps = []
    for item in items:
        gerund = re.match(r"([a-z]+ing)\b", item, re.IGNORECASE)
        if gerund and not item.lower().startswith(("bring", "ring", "sing")):
            steps.append(_from_gerund(gerund.group(1).lower()) + item[gerund.end():])
        else:  # a noun ("two nods", "the sad sound") is a step of its own, not the verb before it elided
            steps.append(f"give {item}" if ELLIPTIC.match(item.lower()) else item)
    return ("and then " if m.group("joined") else "") + ", then ".join(steps)


def _from_gerund(word: str) -> str:
    """'nodding' -> 'nod', 'waving' -> 'wave', 'turning' -> 'turn' (near enough for ranking motifs)."""
    stem = word[:-3]
    if len(stem) > 2 and stem[-1] == stem[-2] and stem[-1] not in "lsz":
        return stem[:-1]
    if stem.endswith(("v", "c", "z")) or (len(stem) > 2 and stem[-1] not in "aeiouwy" and stem[-2] in "aeiou"
                                           and stem[-3] not in "aeiou" and stem[-1] in "kt"):
        return stem + "e"
    return stem


# "Give them some privacy: don't butt in, and keep your eyes off them": after the prohibition, an order of its own
DO_INSTEAD = re.compile(r"[^.;!?]*?,\s*(?:and|but|just|instead|rather)\s+(?!(?:don't|do\s+not|never|no|not|nor|they|he|she|"
                        r"it|you|there|that|this|then|so)\b)[a-z]+", re.IGNORECASE)


def _short_heading(text: str) -> bool:
    """A heading is one short clause ("Show that you are excited:"); "You need to get past, but you are in no
    hurry:" is a step of its own."""
    head = text.strip(" :.;!?")
    if re.search(r"\b(?:\d+(?:\.\d+)?|one|two|three|four|five|half|a\s+quarter)\s+(?:metres?|meters?|cm|centimetres?|centimeters?|"
                 r"degrees?|seconds?|feet|foot|yards?|turns?|steps?)\b", head, re.IGNORECASE):
        return False  # "Drive forward one metre: beep as you set off": a step, how it goes said after the colon
    return len(SPLIT.split(head)) == 1 and "," not in head and len(head.split()) <= 6


def imperative(clause: str) -> bool:
    return not DESCRIPTIVE.match(clause.strip().lower())


def unquoted(text: str) -> str:
    return re.sub(r'"[^"]*"|\u201c[^\u201d]*\u201d|' + SINGLE_QUOTED, " ", text)


# --- conditions the scene decides --------------------------------------------------------------------------------
# "if nobody's standing in front of you", "if anyone waves at you", "if somebody is": a clause that is only a
# condition on who is there or what they do (a condition on coming near is IF_NEAR's, genem.pipeline.compose)
SCENE_IF = re.compile(r"^(?:but\s+|and\s+|or\s+)?(?:only\s+)?(?:if|in\s+case|should)\s+(?:there\s+(?:is|are|'s)\s+)?"
                      r"(?P<who>nobody|no\s*-?\s*one|no\s+person|no\s+people|someone|somebody|anyone|anybody|a\s+person|"
                      r"people|they|he|she)(?P<rest>(?:'s|'re)?\b.*)$", re.IGNORECASE)
# "otherwise keep still", "if not, beep", "or else just wait": the other branch of the condition before
OTHERWISE = re.compile(r"^(?:and\s+|but\s+)?(?:or\s+)?(?:otherwise|else|if\s+not|failing\s+that|in\s+any\s+other\s+case)\b[\s,]*",
                       re.IGNORECASE)
# "either way, ...", "whatever happens, ...", "afterwards, ...": the steps after a branch run in both
AFTER_BRANCH = re.compile(r"^(?:and\s+)?(?:either\s+way|whatever\s+happens|in\s+(?:both|either|any)\s+cases?|"
                          r"afterwards|after\s+that|finally|then\s+in\s+any\s+case)\b[\s,]*", re.IGNORECASE)
_WAVES = re.compile(r"\bwav(?:e|es|ing|ed)\b")
_AHEAD = re.compile(r"\bin\s+front\b|\bin\s+(?:your|the)\s+(?:way|path)\b|\bahead\b|\bblock(?:s|ing)?\b")
_THERE = re.compile(r"^(?:'s|'re|\s+is|\s+are)?\s*(?:(?:standing|sitting|waiting|anywhere)\s+)?(?:there|around|about|"
                    r"nearby|close\s+by|near\s+(?:you|by)|here|present|in\s+(?:the\s+)?(?:room|sight|view))\b")
_ELLIPTIC = re.compile(r"^(?:'s|'re)?\s*(?:is|are|does|do|did|has|have|'s|'re|is\s+there|are\s+there)?\s*"
                       r"(?:n't|not)?\s*(?:there|so)?\s*[,.;]?\s*$")
_NOT = re.compile(r"\b(?:not|never)\b|n't\b")


def scene_condition(clause: str, before: str = "") -> tuple[str, bool] | None:
    """(what the scene is asked, whether it must be so) for a clause that is only such a condition: ``waves``
    (someone waves at the robot), ``ahead`` (someone stands in front of it) or ``there`` (someone is near); an
    elliptic one ("if somebody is") asks what ``before`` asked. None for any other clause."""
    m = SCENE_IF.match(clause.strip().rstrip(" ,.;"))
    if m is None:
        return None
    who, rest = m.group("who").lower(), m.group("rest").lower()
    negated = who.startswith("no") != bool(_NOT.search(rest))  # "if nobody is", "if they don't wave"
    if _WAVES.search(rest):
        kind = "waves"
    elif _AHEAD.search(rest):
        kind = "ahead"
    elif _THERE.match(rest):
        kind = "there"
    elif _ELLIPTIC.match(rest) and before:
        kind = before
    else:
        return None
    return kind, not negated


def branch_labels(parts: list[tuple[str, bool]]) -> list[str]:
    """For each clause, the branch it is in: "" (always done), ``kind`` (done if the scene shows it) or
    ``!kind`` (done if not): "If nobody is in front of you, roll forward; if somebody is, beep" puts the roll
    under ``!ahead`` and the beep under ``ahead``; "otherwise" takes the other branch; "either way" ends them."""
    labels, current, kind = [], "", ""
    for clause, _ in parts:
        c = clause.strip()
        cond = scene_condition(c, kind)
        if cond is not None:
            kind, wanted = cond
            current = kind if wanted else "!" + kind
        elif OTHERWISE.match(c) and current:
            current = current[1:] if current.startswith("!") else "!" + current
        elif AFTER_BRANCH.match(c):
            current = ""
        labels.append(current)
    return labels
