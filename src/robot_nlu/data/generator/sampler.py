"""Sampling annotated instructions from a grammar and an arena.

Every instruction comes with its tokens, one IOB tag per token, the token span of each
command's phrase, one action per phrase and the referent of every pronoun, so nothing is
annotated by hand.
"""
from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Callable, Optional, Sequence

from robot_nlu.data.arena import Arena
from robot_nlu.data.generator.grammar import Grammar, Template
from robot_nlu.data.generator.template import Alt, Node, Pro, Ref, Seq, SlotNode, Word
from robot_nlu.data.iob import runs
from robot_nlu.data.records import Command, Instruction, Slot
from robot_nlu.data.text import tokenize
from robot_nlu.data.words import ARTICLES, POINTING, PRONOUNS, SPEAKER, slot_value

# The pronouns the generator says, weighted as people use them (of words.PRONOUNS).
SAID_PRONOUNS = {"object": ("it", "it", "it", "them"), "person": ("him", "her", "them"), "place": ("there",)}
# Short words a recogniser confuses or loses; swapped among themselves as ASR-like noise.
CONFUSABLE = ("the", "a", "to", "in", "on", "and", "an", "at", "of", "for")


def typo(word: str, rng: random.Random) -> str:
    """``word`` as typed in a hurry: one letter dropped, doubled, swapped with the next, or
    replaced by a neighbour on the keyboard. Slot words get typos too: people's names and
    objects are misspelt, and the character features must carry them."""
    i = rng.randrange(1, len(word) - 1)   # first and last letters are rarely wrong
    kind = rng.randrange(4)
    if kind == 0:
        return word[:i] + word[i + 1:]
    if kind == 1:
        return word[:i] + word[i] + word[i:]
    if kind == 2:
        return word[:i] + word[i + 1] + word[i] + word[i + 2:]
    near = _KEYBOARD_NEIGHBOURS.get(word[i], word[i])
    return word[:i] + rng.choice(near) + word[i + 1:]


# Pointing words keep their spelling: a misspelt "there" would be taken for a new antecedent.
_NO_TYPOS = frozenset().union(*POINTING.values(), SPEAKER)
_ROWS = ("qwertyuiop", "asdfghjkl", "zxcvbnm")
_KEYBOARD_NEIGHBOURS = {c: "".join(r[j] for j in (k - 1, k + 1) if 0 <= j < len(r))
                        for r in _ROWS for k, c in enumerate(r)}


@dataclass
class _Expansion:
    """What expanding one template collects: its slots' word ranges and its pronouns' referents."""
    antecedents: dict                                # pronoun kind -> the latest value of that kind
    slots: list = field(default_factory=list)        # (slot, first word, end word)
    referents: dict = field(default_factory=dict)    # slot -> what its pronoun points at
    vocab: list = field(default_factory=list)        # (list name, first word, end word)


@dataclass(frozen=True)
class SamplerConfig:
    min_commands: int = 1
    max_commands: int = 4
    command_weights: tuple = (0.34, 0.33, 0.23, 0.10)  # for 1, 2, 3, 4 commands
    other_rate: float = 0.12        # share of commands that are out-of-domain / context
    reference_rate: float = 0.5     # chance a later command refers back, when it can
    prefix_rate: float = 0.15
    filler_rate: float = 0.05       # hesitation between commands
    noise_rate: float = 0.0         # ASR-like drop/swap of short words outside slots
    typo_rate: float = 0.0          # a letter dropped, doubled, swapped or mistyped, in any word
    comma_rate: float = 0.3         # written-style commas between commands
    run_on_rate: float = 0.3        # ASR-style: no connective words nor commas at all
    agree_articles: bool = False    # "a"/"an" by the next word, as written commands have them
    chain_rate: float = 0.1         # share of steps that say one of the grammar's chains


class Sampler:
    def __init__(self, grammar: Grammar, arena: Arena, seed: int = 0,
                 config: SamplerConfig = SamplerConfig(),
                 template_filter: Optional[Callable[[Template], bool]] = None,
                 tracked: frozenset = frozenset()):
        self.grammar, self.arena, self.config = grammar, arena, config
        self.tracked = tracked  # lists whose words ``compose`` reports where they stand
        self.rng = random.Random(seed)
        self.keyword_style = grammar.domain.span_style == "keyword"
        keep = template_filter or (lambda t: True)
        self.commands = {a: [t for t in ts if keep(t)] for a, ts in grammar.commands.items()}
        self.commands = {a: ts for a, ts in self.commands.items() if ts}
        self.plain = {a: [t for t in ts if not t.needs] for a, ts in self.commands.items()}
        self.plain = {a: ts for a, ts in self.plain.items() if ts}
        self.other = [t for t in grammar.other if keep(t)] or list(grammar.other)
        self.chains = [c for c in grammar.chains
                       if all(keep(p) for p in c if isinstance(p, Template))]
        self.lists = {k: [tuple(v.split()) for v in vs] for k, vs in arena.lists().items() if vs}
        self._tokens_of: dict[str, list[str]] = {}
        self.slot_kinds = grammar.domain.slot_kinds()

    # ---- one template -------------------------------------------------------------------
    def _expand(self, node: Node, out: list, slot: Optional[str], state: "_Expansion"):
        # Ordered by how often each kind occurs in a template.
        if isinstance(node, Word):
            out.append((node.text, slot))
        elif isinstance(node, Seq):
            for child in node.items:
                self._expand(child, out, slot, state)
        elif isinstance(node, Alt):
            self._expand(self.rng.choice(node.options), out, slot, state)
        elif isinstance(node, Ref):
            start = len(out)
            lex = self.grammar.lexicon.get(node.name)
            if lex is not None:
                self._expand(lex, out, slot, state)
            else:
                for word in self.rng.choice(self.lists[node.name]):
                    out.append((word, slot))
            if node.name in self.tracked:
                state.vocab.append((node.name, start, len(out)))
        elif isinstance(node, SlotNode):
            start = len(out)
            self._expand(node.inner, out, node.name, state)
            state.slots.append((node.name, start, len(out)))
        elif isinstance(node, Pro):
            out.append((node.said or self.rng.choice(SAID_PRONOUNS[node.kind]), slot))
            state.referents[slot] = state.antecedents[node.kind]

    def _words(self, template: Template, antecedents: dict):
        state = _Expansion(antecedents)
        raw: list = []
        self._expand(template.node, raw, None, state)
        if self.config.agree_articles:
            raw = _agreed(raw)
        # Normalise word by word so each token keeps the slot its word came from.
        words, slot_of = [], []
        spans = {}
        index_map = []
        for word, slot in raw:
            index_map.append(len(words))
            toks = self._tokens_of.get(word)
            if toks is None:
                toks = self._tokens_of[word] = tokenize(word)
            for t in toks:
                words.append(t)
                slot_of.append(slot)
        index_map.append(len(words))
        values = []
        for name, a, b in state.slots:
            a, b = index_map[a], index_map[b]
            if self.keyword_style:
                while a < b and words[a] in ARTICLES:
                    slot_of[a] = None
                    a += 1
            if a < b:
                spans[a] = name
                values.append((name, a, b))
        tags = []
        for i, slot in enumerate(slot_of):
            tags.append("O" if slot is None else ("B-" if i in spans else "I-") + slot)
        vocab = [(index_map[a], index_map[b], name) for name, a, b in state.vocab]
        return words, tags, values, state.referents, vocab

    # ---- one instruction ----------------------------------------------------------------
    def _choose(self, first: bool, antecedents: dict, lead: bool = False) -> Template:
        cfg, rng = self.config, self.rng
        if lead and self.grammar.leads:
            # one draw for all leads, so that each begins chains at the rate it was given
            r, edge = rng.random(), 0.0
            for action, rate in self.grammar.leads.items():
                edge += rate
                if r < edge:
                    if action in self.plain:
                        return rng.choice(self.plain[action])
                    break
        if rng.random() < cfg.other_rate:
            return rng.choice(self.other)
        action = rng.choice(list(self.commands))
        if not first and rng.random() < cfg.reference_rate:
            linked = [t for t in self.commands[action] if t.needs and t.needs <= antecedents.keys()]
            if linked:
                return rng.choice(linked)
        return rng.choice(self.plain.get(action) or self.plain[rng.choice(list(self.plain))])

    def _noise(self, words: list, tags: list):
        rate, typos, rng = self.config.noise_rate, self.config.typo_rate, self.rng
        out_w, out_t = [], []
        for w, t in zip(words, tags):
            if t == "O" and len(w) <= 3 and rng.random() < rate:
                if rng.random() < 0.5:
                    continue
                w = rng.choice(CONFUSABLE)
            elif typos and len(w) >= 4 and w.isalpha() and w not in _NO_TYPOS and rng.random() < typos:
                w = typo(w, rng)
            out_w.append(w)
            out_t.append(t)
        return out_w, out_t

    def _as_context(self, k: int, commands: list, spans: list, tags: list, mentions: list) -> None:
        """Wish ``k`` becomes context when a later command refers back to what it names:
        "i need my watch, bring it to me" asks for one bringing, not two."""
        named = {s.value for s in commands[k].slots}
        if not any(s.referent in named for c in commands[k + 1:] for s in c.slots if s.referent):
            return
        a, b = spans[k]
        found = runs(tags[a:b])
        mentions.extend((a + r.start, a + r.end, r.name) for r in found)
        tags[a:b] = ["O"] * (b - a)
        commands[k] = Command(self.grammar.domain.other_action, [], phrase=commands[k].phrase)

    def _as_grasp(self, k: int, commands: list) -> None:
        """Fetch ``k`` is a grasp when a later command delivers what it names: "get the plates
        and put them in the sink" picks the plates up, and the placing carries them."""
        named = {s.value for s in commands[k].slots}
        later = [c for c in commands[k + 1:] if c.action in self.grammar.delivered_by]
        if any(s.referent in named for c in later for s in c.slots if s.referent):
            c = commands[k]
            commands[k] = Command(self.grammar.delivered[c.action], c.slots, phrase=c.phrase)

    def instruction(self, ident: str = "") -> Instruction:
        return self.traced_instruction(ident)[0]

    def traced_instruction(self, ident: str = "") -> tuple[Instruction, list[str]]:
        """An instruction and the id of the template each of its commands was said from, so
        that a held-out-template score can say which templates the model does not carry over
        to. The same draws as ``instruction``."""
        cfg, rng = self.config, self.rng
        count = rng.choices(range(cfg.min_commands, cfg.max_commands + 1),
                            weights=cfg.command_weights[:cfg.max_commands - cfg.min_commands + 1])[0]
        build = _Build()
        run_on = rng.random() < cfg.run_on_rate
        if rng.random() < cfg.prefix_rate:
            self._say(build, rng.choice(self.grammar.prefixes))
        i = 0
        while i < count:
            if i and not run_on:
                joint = rng.choice(self.grammar.connectives)
                if rng.random() < cfg.filler_rate:
                    joint = f"{joint} {rng.choice(self.grammar.fillers)}"
                if rng.random() < cfg.comma_rate and not joint.startswith(","):
                    joint = ", " + joint
                self._say(build, joint)
            # a chain's commands count towards the instruction's, so the count stays as drawn
            fits = [c for c in self.chains if _size(c) <= count - i]
            if fits and rng.random() < cfg.chain_rate:
                chain = rng.choice(fits)
                self._chain(build, chain)
                i += _size(chain)
            else:
                self._add(build, self._choose(i == 0, build.antecedents, lead=i == 0 and count > 1))
                i += 1
        return self._finish(build, ident), build.templates

    def compose(self, parts: Sequence, ident: str = "") -> tuple[Instruction, list]:
        """One instruction said exactly as ``parts`` go: a template is a command, a string the
        words between commands. Also returns the spans of the ``tracked`` lists' words, as
        (first token, end token, list name): what the official generator's vocabulary put in."""
        build = _Build()
        for part in parts:
            if isinstance(part, str):
                self._say(build, part)
            else:
                self._add(build, part)
        return self._finish(build, ident), build.vocab

    # ---- the parts of an instruction ----------------------------------------------------
    def _say(self, build: "_Build", words: str) -> None:
        """Words that belong to no command (a prefix, a connective)."""
        build.text_parts.append(words)
        toks = tokenize(words)
        build.tokens += toks
        build.tags += ["O"] * len(toks)

    def _chain(self, build: "_Build", chain: tuple) -> None:
        """A chain's commands in order, its joining words belonging to none of them."""
        for part in chain:
            if isinstance(part, Template):
                self._add(build, part)
            else:
                raw: list = []
                self._expand(part, raw, None, _Expansion(build.antecedents))
                self._say(build, " ".join(w for w, _ in raw))

    def _add(self, build: "_Build", template: Template) -> None:
        domain = self.grammar.domain
        words, wtags, values, referents, vocab = self._words(template, build.antecedents)
        if self.config.noise_rate or self.config.typo_rate:
            noisy, noisy_tags = self._noise(words, wtags)
            # a recogniser that drops the "ok" of "..., ok" still heard a phrase: noise never
            # leaves a command with no words
            if noisy:
                words, wtags = noisy, noisy_tags
                values = runs(wtags)  # noise may have dropped or swapped tagged words
        start = len(build.tokens)
        build.vocab += [(start + a, start + b, name) for a, b, name in vocab]
        build.tokens += words
        build.tags += wtags
        build.spans.append((start, len(build.tokens)))
        build.templates.append(template.id)
        build.text_parts.append(" ".join(words))
        slots = []
        for name, a, b in values:
            value = slot_value(name, words[a:b], self.keyword_style)
            ref = referents.get(name, "")
            if template.action != domain.other_action:
                slots.append(Slot(name, value, ref))
            else:
                build.mentions.append((start + a, start + b, name))
            # A later pronoun refers to the most recent mention, pronouns resolved through.
            kind = self.slot_kinds.get(name)
            # (a possessive pronoun, "his", is no pronoun of words.PRONOUNS but has a referent)
            if kind and ref:
                build.antecedents[kind] = ref
            elif kind and value not in PRONOUNS[kind] and value not in SPEAKER:
                build.antecedents[kind] = value
        if template.action == domain.other_action:
            build.tags[start:] = ["O"] * (len(build.tokens) - start)
        elif template.wish:
            build.wishes.append(len(build.commands))
        if template.fetch:
            build.fetches.append(len(build.commands))
        build.commands.append(Command(template.action, slots, phrase=" ".join(words)))

    def _finish(self, build: "_Build", ident: str) -> Instruction:
        for k in build.wishes:
            self._as_context(k, build.commands, build.spans, build.tags, build.mentions)
        for k in build.fetches:
            self._as_grasp(k, build.commands)
        text = " ".join(p for p in build.text_parts if p).replace(" ,", ",")
        return Instruction(text=" ".join(text.split()), commands=build.commands, id=ident,
                           tokens=build.tokens, tags=build.tags, spans=build.spans,
                           mentions=build.mentions)


@dataclass
class _Build:
    """An instruction while it is being said."""
    tokens: list = field(default_factory=list)
    tags: list = field(default_factory=list)
    spans: list = field(default_factory=list)
    commands: list = field(default_factory=list)
    text_parts: list = field(default_factory=list)
    mentions: list = field(default_factory=list)
    antecedents: dict = field(default_factory=dict)
    wishes: list = field(default_factory=list)
    fetches: list = field(default_factory=list)
    vocab: list = field(default_factory=list)
    templates: list = field(default_factory=list)   # the template id of each command


def _size(chain: tuple) -> int:
    return sum(isinstance(p, Template) for p in chain)


def _agreed(raw: list) -> list:
    """(word, slot) pairs with each "a"/"an" agreeing with the word after it."""
    out = list(raw)
    for i in range(len(out) - 1):
        if out[i][0] in ("a", "an"):
            out[i] = ("an" if out[i + 1][0][:1] in "aeiou" else "a", out[i][1])
    return out
