"""Which words call for which gesture, and the sentences around them.

Each gesture class has over forty phrasings in families: one family a way of saying it ("hi ...",
"good morning ...", "welcome ..."), its members the template's synonyms and paraphrases. Whole
families are held out of training (demo corpus v4; v2 and v3 held out one phrase a class), so a
test asks whether the model generalises from the words' meaning rather than from a sound it
heard. The family of each class that holds the phrase v3 held out stays held out, so that v3's
test split keeps its meaning as a benchmark.

A phrase is spoken alone, before or after a neutral clause, or inside a context sentence of its
class ("Hi folks, great to see all of you here."): a user's speech puts a trigger inside longer
sentences, and demo v11, trained on corpus v3, which never had them, missed it there. Some contexts
are held out too. Neutral sentences and contexts hold none of the phrases, so only the phrases
predict a gesture.
"""
from __future__ import annotations

import itertools
import re
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Family:
    """One way of saying a class's phrase; `held_out`: heard only outside the train split."""

    name: str
    phrases: tuple[str, ...]
    held_out: bool = False


def _expand(*templates: str) -> tuple[str, ...]:
    """Every phrasing of templates like "{hi|hello} {there|folks}", in order, without repeats."""
    out: list[str] = []
    for template in templates:
        parts = re.split(r"\{([^}]*)\}", template)
        choices = [part.split("|") if i % 2 else [part] for i, part in enumerate(parts)]
        for combination in itertools.product(*choices):
            phrase = " ".join("".join(combination).split())
            if phrase not in out:
                out.append(phrase)
    return tuple(out)


_F = Family
# The families of each class. The first held-out family of a class holds the phrase demo corpus v3
# held out (its last phrase then); every other v3 phrase is in a trained family.
FAMILIES: dict[str, tuple[Family, ...]] = {
    "bow": (
        _F("thanks", _expand("thank you", "thank you {very much|so much|all|again}", "thanks a {lot|million}",
                             "many thanks", "thanks {so much|again|everyone}")),
        _F("appreciation", ("much appreciated", "I really appreciate it", "I appreciate your help",
                            "it is an honour", "I owe you one", "that is very kind of you")),
        _F("apology", _expand("my apologies", "I am {so|terribly} sorry", "{|please} forgive me",
                              "sorry {about that|for the trouble}", "I apologise", "pardon me")),
        _F("meeting", _expand("{nice|pleased|lovely|great} to meet you", "it is a pleasure to meet you",
                              "how do you do")),
        _F("gratitude", _expand("I am {very|so|deeply} grateful", "with gratitude", "much obliged",
                                "my sincere gratitude"), held_out=True),
        _F("regret", ("I deeply regret that", "my deepest regrets", "I regret the mistake", "that was my fault"),
           held_out=True),
    ),
    "bye": (
        _F("see-you", _expand("see you {later|soon|tomorrow|around|next week|on Monday|in a bit}",
                              "see you all later")),
        _F("take-care", ("take care", "take care of yourself", "take it easy", "look after yourself", "stay safe")),
        _F("leaving", ("bye for now", "I am off", "gotta go", "I have to run", "I must be going",
                       "time for me to leave", "I am heading out")),
        _F("talk-later", ("talk to you later", "until next time", "speak to you soon", "until tomorrow",
                          "talk soon", "until we meet again")),
        _F("nice-day", ("have a good night", "have a nice day", "have a good one", "enjoy your evening",
                        "have a great weekend", "enjoy the rest of your day", "cheerio")),
        _F("catch-you", _expand("catch you {later|soon|around|next time}", "catch ya"), held_out=True),
        _F("slang", ("peace out", "ciao for now", "ta ta for now", "I am outta here"), held_out=True),
    ),
    "byebye": (
        _F("goodbye", _expand("goodbye", "goodbye {everyone|everybody|all|folks|team|my friends}",
                              "goodbye and good luck", "time to say goodbye")),
        _F("bye-bye", _expand("bye bye", "bye bye {now|everyone|all|friends}")),
        _F("farewell", _expand("farewell", "farewell {my friends|friends|everyone|to you all}", "a fond farewell")),
        _F("goodnight", _expand("goodnight {everyone|all|folks}", "goodnight and sleep well", "night night")),
        _F("travels", ("bon voyage", "safe travels", "adieu", "safe journey home", "travel safely", "safe trip",
                       "have a safe flight")),
        _F("so-long", _expand("so long {everybody|everyone|friends}", "so long and good luck", "so long for now"),
           held_out=True),
        _F("foreign", ("au revoir", "sayonara", "arrivederci", "adios amigos"), held_out=True),
    ),
    "guide": (
        _F("this-way", _expand("{|right} this way", "this way {please|everyone}", "step this way", "that way")),
        _F("over-there", _expand("{|just|right} over there", "it is over there", "the one over there")),
        _F("follow", ("follow me", "follow me please", "let me show you", "after you", "let me lead the way",
                      "I will show you the way", "let me take you there")),
        _F("directions", ("down the hall", "go straight ahead", "take the stairs", "the door on the left",
                          "the exit is there", "through here", "step inside", "to your right", "on your left",
                          "up the stairs", "the second door", "turn left here", "out the back",
                          "the room at the end")),
        _F("corner", _expand("{just|} around the corner", "round the corner", "past the corner",
                             "it is around the bend"), held_out=True),
        _F("landmarks", ("you will find it downstairs", "the lift is behind you", "across the lobby",
                         "beyond those doors", "next to the lifts"), held_out=True),
    ),
    "call": (
        _F("come", _expand("come {here|closer|over here|with me|and see|along|in|inside|quickly|back here}")),
        _F("join", ("join us", "join me", "join in", "why not join us", "come join us", "you should join us",
                    "join the group")),
        _F("hurry", ("hurry up", "quick, over here", "get over here", "quickly now", "hurry over")),
        _F("gather", ("gather round", "everyone, come in", "step closer", "gather together", "everybody gather here",
                      "assemble here", "line up here", "huddle up")),
        _F("beckon", ("over here, please", "you there, come", "I need you here", "can you come here")),
        _F("come-on", _expand("come on {over|down|then|through}"), held_out=True),
        _F("summon", ("front and centre", "rally round", "approach please", "draw near"), held_out=True),
    ),
    "wave": (
        _F("hello", _expand("hello", "hello {everyone|everybody|again|there|folks|all}", "hello and welcome")),
        _F("hi", _expand("hi", "hi {there|folks|everyone|all|guys|team|again}", "hiya")),
        _F("hey", _expand("hey", "hey {there|everyone|folks|guys|all}", "howdy", "howdy folks")),
        _F("time-of-day", _expand("good {morning|afternoon|evening}", "good {morning|afternoon|evening} everyone",
                                  "good morning folks", "morning all", "evening everyone")),
        _F("welcome", _expand("welcome", "welcome {everyone|back|aboard|to the show|in}",
                              "a warm welcome to you all")),
        _F("greetings", _expand("greetings {friends|everyone|all}", "warm greetings", "greetings and salutations",
                                "salutations"), held_out=True),
        _F("whats-up", ("what's up", "what's up everyone", "how's it going", "how are you all doing",
                        "yo, everyone"), held_out=True),
    ),
    "raise-up": (
        _F("question", _expand("I have a {|quick} question", "{one|quick} question", "may I ask {|something}",
                               "can I ask a question", "a question please", "question for you")),
        _F("interrupt", _expand("excuse me", "sorry to interrupt", "wait a {second|minute}", "{hold|hang} on",
                                "{one|just a} moment", "pardon the interruption")),
        _F("volunteer", ("pick me", "me, me", "I know the answer", "I know this one", "ooh, ooh", "I want to answer",
                         "I volunteer", "let me try", "I can answer that")),
        _F("contribute", ("if I may", "let me add something", "I would like to add", "a small point",
                          "one more thing", "may I add something", "I have a comment")),
        _F("say-something", _expand("{can|could} I say something", "can I say a word", "can I speak"),
           held_out=True),
        _F("floor", ("point of order", "may I have the floor", "objection", "I object"), held_out=True),
    ),
    "respond": (
        _F("agree", ("I agree", "I totally agree", "I agree with you", "agreed", "I could not agree more",
                     "fair point")),
        _F("affirm", ("exactly", "of course", "that's right", "sure", "indeed", "definitely", "true", "you bet",
                      "certainly", "precisely", "quite right", "right you are")),
        _F("understand", ("yes, I see", "got it", "makes sense", "I understand", "understood",
                          "I see what you mean", "that makes sense", "point taken", "noted")),
        _F("backchannel", ("uh huh", "mm hmm", "yeah", "yep", "oh yes")),
        _F("absolutely", ("yes, absolutely", "absolutely", "absolutely right", "oh absolutely", "absolutely so"),
           held_out=True),
        _F("no-doubt", ("without a doubt", "no doubt about it", "naturally", "by all means", "undoubtedly"),
           held_out=True),
    ),
}
GESTURE_CLASSES: tuple[str, ...] = tuple(FAMILIES)
PHRASES: dict[str, tuple[str, ...]] = {c: tuple(p for f in fs for p in f.phrases) for c, fs in FAMILIES.items()}
_FAMILY_OF = {(c, p): f for c, fs in FAMILIES.items() for f in fs for p in f.phrases}

# Context sentences of each class: "{}" is the phrase. The last two of each class are held out (val
# and the held-out splits only), so a test can ask about a context the model never heard.
CONTEXTS: dict[str, tuple[str, ...]] = {
    "bow": ("{} for your kind help", "{} for coming today", "{}, that means a lot to me", "oh, {}, really",
            "{} for waiting so patiently", "honestly, {}, you did a great job"),
    "bye": ("{}, I will send the notes tonight", "okay everyone, {}", "{}, drive home carefully",
            "it is getting late, so {}", "{}, and good luck with the move", "well, {}, it was a long day"),
    "byebye": ("{}, it was wonderful working with you", "and with that, {}", "{}, this was my last day here",
               "the show is over, so {}", "{}, we will miss you all", "from all of us, {}"),
    "guide": ("for the meeting room, {}", "{}, the room is ready for you", "if you need the library, {}",
              "{}, it is only a short walk", "looking for the cafe? {}", "{}, mind the step"),
    "call": ("{}, I want to show you something", "{}, the food is ready", "{}, we are about to start",
             "you two, {}", "{}, there is room for everyone", "{}, look at this picture"),
    "wave": ("{}, great to see all of you here", "{}, it is good to be back", "{}, I hope you are all well",
             "{}, we have a lot to cover today", "{}, nice to have you with us", "{}, glad you could make it"),
    "raise-up": ("{}, about the second slide", "{}, how long does it take?", "{}, what does that word mean?",
                 "{}, who is in charge of this?", "{}, is that really the case?", "{}, I think we missed one"),
    "respond": ("{}, that is how I see it too", "{}, we should do that", "oh, {}, good idea",
                "{}, the numbers agree with you", "{}, I was thinking the same", "{}, let us go with it"),
}
_HELD_OUT_CONTEXTS = 2

# Source clip contents (Bandai Namco names) -> gesture class.
_CLIP_CLASSES = {
    "bow": "bow", "bye": "bye", "byebye": "byebye", "guide": "guide", "call": "call", "respond": "respond",
    "wave-left-hand": "wave", "wave-right-hand": "wave", "wave-both-hands": "wave",
    "raise-up-left-hand": "raise-up", "raise-up-right-hand": "raise-up", "raise-up-both-hands": "raise-up",
}

_SUBJECTS = ("the report", "our team", "the meeting", "my neighbour", "the new plan", "this project",
             "the weather", "the budget", "the garden", "our schedule", "the museum", "the kitchen",
             "the library", "my cousin", "the committee", "the software", "the train", "the market")
_VERBS = ("looks", "seems", "turned out", "became", "was", "sounds", "felt", "remains", "appears")
_COMPLEMENTS = ("a little slow", "rather busy", "much better than before", "very quiet",
                "surprisingly simple", "fairly expensive", "almost finished", "pretty normal",
                "a bit complicated", "really pleasant", "quite ordinary", "rather cold", "mostly fine")
_TAILS = ("", "", "", " this week", " in the end", " today", " after all", " as usual",
          " since the spring", " on most days", " to be honest")
_OPENERS = ("well", "so", "anyway", "actually", "honestly", "you know", "by the way", "in fact")
_CLAUSES = ("we talked about the numbers", "the office opened early", "the coffee was still warm",
            "nobody had any news", "the printer stopped working", "we waited for the bus",
            "the lights were dim", "the answer was in the notes", "people kept arriving",
            "the forecast changed again", "the tickets sold out", "the windows were open",
            "we cleaned the tables", "the story made sense", "the music was soft")
_SHORT = ("okay", "alright", "not bad", "let me think", "hmm", "interesting", "probably", "fair enough",
          "right", "well, maybe", "I suppose", "sounds fine")
# How a gesture sentence places its phrase (demo corpus v4 added "context")
PLACEMENTS = ("alone", "first", "after", "context")
_PLACEMENT_WEIGHTS = (0.15, 0.25, 0.25, 0.35)


@dataclass(frozen=True)
class Sentence:
    """A sentence's text; for a gesture sentence, its class, phrase, the phrase's characters, and
    the context sentence it sits in (None: alone or beside a neutral clause)."""

    text: str
    gesture: str | None = None
    phrase: str | None = None
    phrase_chars: tuple[int, int] | None = None  # [start, end) in `text`
    context: str | None = None


def clip_class(content: str) -> str | None:
    """The gesture class of a source clip's content name, or None for other motions."""
    return _CLIP_CLASSES.get(content)


def family_of(gesture: str, phrase: str) -> Family:
    """The family of one of a class's phrasings."""
    return _FAMILY_OF[(gesture, phrase)]


def is_held_out(phrase: str, gesture: str | None = None) -> bool:
    """Is this phrasing (of `gesture`, or of any class) kept out of the training split?"""
    return any(f.held_out for (c, p), f in _FAMILY_OF.items() if p == phrase and gesture in (None, c))


def phrases_for(gesture: str, held_out: bool) -> tuple[str, ...]:
    """The phrasings of a class: those of its training families, or of its held-out ones."""
    return tuple(p for f in FAMILIES[gesture] if f.held_out == held_out for p in f.phrases)


def contexts_for(gesture: str, held_out: bool) -> tuple[str, ...]:
    """A class's context sentences: the trained ones, or the held-out ones."""
    contexts = CONTEXTS[gesture]
    return contexts[-_HELD_OUT_CONTEXTS:] if held_out else contexts[:-_HELD_OUT_CONTEXTS]


def is_held_out_context(context: str) -> bool:
    return any(context in contexts[-_HELD_OUT_CONTEXTS:] for contexts in CONTEXTS.values())


def neutral_sentence(rng: np.random.Generator) -> Sentence:
    """A sentence that calls for no gesture: one or two plain clauses."""
    body = _statement(rng)
    if rng.random() < 0.4:
        body = f"{body}, and {_pick(rng, _CLAUSES)}"
    if rng.random() < 0.3:
        body = f"{_pick(rng, _OPENERS)}, {body}"
    return Sentence(text=_capitalise(body) + _pick(rng, (".", ".", ".", "!")))


def short_neutral_sentence(rng: np.random.Generator) -> Sentence:
    """A remark of a word or three that calls for no gesture."""
    return Sentence(text=_capitalise(_pick(rng, _SHORT)) + _pick(rng, (".", "!", "...")))


def gesture_sentence(rng: np.random.Generator, gesture: str, phrase: str, alone: bool = False,
                     held_out_context: bool = False) -> Sentence:
    """A sentence with `phrase` alone, first, after a neutral clause, or inside one of its class's
    context sentences (a held-out one where `held_out_context`)."""
    placement = "alone" if alone else PLACEMENTS[int(rng.choice(len(PLACEMENTS), p=_PLACEMENT_WEIGHTS))]
    context = None
    if placement == "alone":
        prefix, suffix = "", ""
    elif placement == "first":
        prefix, suffix = "", f", {_statement(rng)}"
    elif placement == "after":
        prefix, suffix = f"{_pick(rng, _OPENERS + _CLAUSES)}, ", ""
    else:
        context = _pick(rng, contexts_for(gesture, held_out_context))
        prefix, suffix = context.split("{}")
    ending = "" if suffix.endswith("?") else _pick(rng, (".", ".", "!"))  # a question context has its own
    text = _capitalise(prefix + phrase + suffix) + ending
    return Sentence(text=text, gesture=gesture, phrase=phrase,
                    phrase_chars=(len(prefix), len(prefix) + len(phrase)), context=context)


def _statement(rng: np.random.Generator) -> str:
    return f"{_pick(rng, _SUBJECTS)} {_pick(rng, _VERBS)} {_pick(rng, _COMPLEMENTS)}{_pick(rng, _TAILS)}"


def _pick(rng: np.random.Generator, options: tuple[str, ...]) -> str:
    return options[int(rng.integers(len(options)))]


def _capitalise(text: str) -> str:
    return text[:1].upper() + text[1:]
