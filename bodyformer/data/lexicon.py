"""Which words call for which gesture, and the neutral sentences around them.

Each gesture class has several phrasings; the last one of each is held out of training, so a
test can ask whether the model generalises from the words' meaning rather than their sound.
Neutral sentences hold none of the phrases (only common words like "the"), so only the phrases
predict a gesture.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

# The class names, and the phrasings that call for each: thirteen trained, in varied words, and the
# last one held out, whose words are mostly never heard in training (demo corpus v2; v1 had four).
PHRASES: dict[str, tuple[str, ...]] = {
    "bow": ("thank you", "nice to meet you", "thank you very much", "my apologies", "thanks a lot",
            "I am so sorry", "much appreciated", "pleased to meet you", "many thanks", "forgive me",
            "it is an honour", "I owe you one", "sorry about that", "I am very grateful"),
    "bye": ("see you later", "bye for now", "take care", "see you soon", "see you tomorrow",
            "have a good night", "until next time", "talk to you later", "I am off", "gotta go",
            "see you around", "have a nice day", "cheerio", "catch you later"),
    "byebye": ("goodbye", "bye bye", "goodbye everyone", "farewell", "goodbye all", "farewell my friends",
               "bye bye now", "goodnight everyone", "time to say goodbye", "adieu", "bon voyage",
               "safe travels", "goodbye and good luck", "so long everybody"),
    "guide": ("this way", "over there", "follow me", "down the hall", "right this way", "after you",
              "step inside", "the exit is there", "go straight ahead", "take the stairs",
              "the door on the left", "let me show you", "through here", "just around the corner"),
    "call": ("come here", "come closer", "come over here", "join us", "get over here", "come with me",
             "come and see", "hurry up", "quick, over here", "come along", "gather round",
             "everyone, come in", "step closer", "come on over"),
    "wave": ("hello everyone", "hi there", "hello", "good morning everyone", "hey", "hi", "good afternoon",
             "welcome", "hey there", "good evening everyone", "howdy", "hiya", "hello again",
             "greetings friends"),
    "raise-up": ("I have a question", "excuse me", "may I ask something", "pick me", "one question",
                 "wait a second", "hold on", "sorry to interrupt", "if I may", "quick question",
                 "me, me", "I know the answer", "let me add something", "can I say something"),
    "respond": ("yes, I see", "I agree", "exactly", "of course", "that's right", "sure", "indeed",
                "you bet", "true", "definitely", "makes sense", "got it", "uh huh", "yes, absolutely"),
}
GESTURE_CLASSES: tuple[str, ...] = tuple(PHRASES)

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


@dataclass(frozen=True)
class Sentence:
    """A sentence's text; for a gesture sentence, its class, phrase and the phrase's characters."""

    text: str
    gesture: str | None = None
    phrase: str | None = None
    phrase_chars: tuple[int, int] | None = None  # [start, end) in `text`


def clip_class(content: str) -> str | None:
    """The gesture class of a source clip's content name, or None for other motions."""
    return _CLIP_CLASSES.get(content)


def is_held_out(phrase: str) -> bool:
    """Is this phrasing kept out of the training split?"""
    return any(phrase == phrases[-1] for phrases in PHRASES.values())


def phrases_for(gesture: str, held_out: bool) -> tuple[str, ...]:
    """The phrasings of a class: the training ones, or only the held-out one."""
    return PHRASES[gesture][-1:] if held_out else PHRASES[gesture][:-1]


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


def gesture_sentence(rng: np.random.Generator, gesture: str, phrase: str, alone: bool = False) -> Sentence:
    """A sentence with `phrase` alone, first, or after a neutral clause."""
    placement = "alone" if alone else rng.choice(("alone", "first", "after"), p=(0.2, 0.4, 0.4))
    if placement == "alone":
        prefix, suffix = "", ""
    elif placement == "first":
        prefix, suffix = "", f", {_statement(rng)}"
    else:
        prefix, suffix = f"{_pick(rng, _OPENERS + _CLAUSES)}, ", ""
    text = _capitalise(prefix + phrase + suffix) + _pick(rng, (".", ".", "!"))
    return Sentence(text=text, gesture=gesture, phrase=phrase,
                    phrase_chars=(len(prefix), len(prefix) + len(phrase)))


def _statement(rng: np.random.Generator) -> str:
    return f"{_pick(rng, _SUBJECTS)} {_pick(rng, _VERBS)} {_pick(rng, _COMPLEMENTS)}{_pick(rng, _TAILS)}"


def _pick(rng: np.random.Generator, options: tuple[str, ...]) -> str:
    return options[int(rng.integers(len(options)))]


def _capitalise(text: str) -> str:
    return text[:1].upper() + text[1:]
