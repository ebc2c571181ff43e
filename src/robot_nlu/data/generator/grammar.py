"""A domain's command grammar, loaded from YAML and checked against the domain and arena lists."""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from robot_nlu.data.domain import Domain
from robot_nlu.data.generator import template
from robot_nlu.data.text import tokenize
from robot_nlu.data.yamlfile import load_mapping
from robot_nlu.paths import config_dir

# The ``$name`` lists every arena provides (see Arena.lists).
ARENA_LISTS = ("name", "room", "placement", "location", "place", "object", "category",
               "category_singular", "gesture", "pose", "clothes", "tell", "question")


@dataclass(frozen=True)
class Template:
    id: str                      # "take/3", "other/0": what held-out template splits name
    action: str
    node: tuple
    needs: frozenset             # pronoun kinds that need an antecedent
    slots: tuple[str, ...]
    # A wish ("i need my watch", written "~ i need ..."): the command when said alone, context
    # (`other`, its slots mentions) when a later command refers back to what it names.
    wish: bool = False
    # A fetch ("get the plates", written "^ get ..."): the command when said alone, the
    # grammar's ``delivered`` action (a grasp) when a later command delivers what it names
    # ("get the plates and put them in the sink").
    fetch: bool = False


@dataclass(frozen=True)
class Grammar:
    domain: Domain
    lexicon: dict[str, tuple]
    commands: dict[str, tuple[Template, ...]]   # action -> templates
    other: tuple[Template, ...]
    connectives: tuple[str, ...]
    prefixes: tuple[str, ...]
    fillers: tuple[str, ...]
    # action -> how often an instruction of several commands begins with it, beside the
    # uniform draw (every split alike): GPSR chains most often begin by going somewhere ("go to
    # the kitchen, find the milk"), and a splitter that rarely sees that opening reads the two
    # as one command.
    leads: dict = field(default_factory=dict)
    # Several commands said as one sentence whose parts do not stand alone ("go to the kitchen
    # to get me a soda", "count the cups and tell me how many there are"): each chain is a
    # tuple of Templates and joining words (template nodes without slots), said in order.
    chains: tuple = ()
    # ``^`` templates: action -> the action it becomes when a later command of ``delivered_by``
    # refers back to what it names.
    delivered: dict = field(default_factory=dict)
    delivered_by: frozenset = frozenset()

    def templates(self) -> list[Template]:
        return ([t for ts in self.commands.values() for t in ts] + list(self.other)
                + [p for c in self.chains for p in c if isinstance(p, Template)])

    def glue_words(self) -> set:
        """Every word said between commands: connectives, prefixes, fillers and chain joiners."""
        words = set()
        for phrase in self.connectives + self.prefixes + self.fillers:
            words.update(tokenize(phrase))
        for chain in self.chains:
            for part in chain:
                if not isinstance(part, Template):
                    words.update(t for n in template.walk(part) if isinstance(n, template.Word)
                                 for t in tokenize(n.text))
        return words


def _parsed(check, container, key, text):
    """One template of a YAML file, or a ConfigError naming its line."""
    if not isinstance(text, str):
        check.fail(container, key, f"a template must be a string, got {text!r}")
    try:
        return template.parse(text)
    except template.TemplateError as exc:
        check.fail(container, key, str(exc))


def _lexicon_files(check, data: dict) -> dict:
    """The entries of the shared word lists a grammar names under ``lexicon_files``
    (config/lexicons/NAME.yaml: entry -> list of alternatives), so that both domains draw
    unknown names and objects from the same large lists."""
    names = data.get("lexicon_files", [])
    if not isinstance(names, list) or not all(isinstance(n, str) and re.fullmatch(r"[a-z0-9_]+", n) for n in names):
        check.fail(data, "lexicon_files", "'lexicon_files' must be a list of names under config/lexicons/")
    out: dict = {}
    for name in names:
        path = config_dir() / "lexicons" / f"{name}.yaml"
        if not path.is_file():
            check.fail(data, "lexicon_files", f"no lexicon file {path}")
        entries, file_check = load_mapping(path, "a lexicon file")
        for entry, alts in entries.items():
            if not isinstance(alts, list) or not alts:
                file_check.fail(entries, entry, f"lexicon entry '{entry}' must be a non-empty list")
            if entry in out:
                file_check.fail(entries, entry, f"lexicon entry '{entry}' is in two lexicon files")
            out[entry] = template.Alt(tuple(_parsed(file_check, alts, i, alt) for i, alt in enumerate(alts)))
    return out


def load_lexicon(check, data: dict) -> dict:
    """A grammar file's ``lexicon`` and the shared word lists it names under ``lexicon_files``."""
    lex_data = check.mapping(data, "lexicon")
    lexicon = {}
    for name, alts in lex_data.items():
        alts = alts if isinstance(alts, list) else [alts]
        lexicon[name] = template.Alt(tuple(_parsed(check, lex_data, name, a) for a in alts))
    for name, node in _lexicon_files(check, data).items():
        if name in lexicon:
            check.fail(lex_data, name, f"lexicon entry '{name}' is also in a lexicon file")
        lexicon[name] = node
    return lexicon


def make_template(check, domain: Domain, known: set, container, key, text, action: str, tid: str) -> Template:
    """One template of ``action``, checked against the domain (its slots) and the lists
    ``known`` (lexicon entries and arena lists); a mistake is a ConfigError naming its line."""
    wish = isinstance(text, str) and text.startswith("~")
    if wish:
        if action == domain.other_action:
            check.fail(container, key, "'~' marks a wish of an action; an out-of-domain template is context already")
        text = text[1:]
    fetch = isinstance(text, str) and text.startswith("^")
    if fetch:
        text = text[1:]
    node = _parsed(check, container, key, text)
    slots, needs, inside = [], set(), {}
    for n in template.walk(node):
        if isinstance(n, template.Ref) and n.name not in known:
            check.fail(container, key, f"unknown list ${n.name} (neither in the lexicon nor an arena list)")
        if isinstance(n, template.SlotNode):
            if n.name not in domain.slots:
                check.fail(container, key, f"unknown slot '{n.name}' for domain {domain.name}")
            if action != domain.other_action and not domain.allows(action, n.name):
                check.fail(container, key, f"action '{action}' may not carry slot '{n.name}'")
            slots.append(n.name)
            for m in template.walk(n.inner):
                if isinstance(m, template.Pro):
                    inside[id(m)] = n.name
        if isinstance(n, template.Pro):
            needs.add(n.kind)
    for n in template.walk(node):
        if isinstance(n, template.Pro) and id(n) not in inside:
            check.fail(container, key, f"pronoun @{n.kind} must stand inside a slot")
    return Template(tid, action, node, frozenset(needs), tuple(slots), wish, fetch)


def open_grammar(domain: Domain, path: Path, what: str = "grammar") -> tuple:
    """A grammar file of ``domain`` read with its lexicon: (data, checker, lexicon, the names
    a ``$`` may use)."""
    data, check = load_mapping(path, f"a {what} file")
    if data.get("domain") != domain.name:
        check.fail(data, "domain" if "domain" in data else None,
                   f"{what} is for domain {data.get('domain')!r}, not {domain.name!r}")
    lexicon = load_lexicon(check, data)
    return data, check, lexicon, set(lexicon) | set(ARENA_LISTS)


def load_grammar(domain: Domain, path: str | Path | None = None) -> Grammar:
    path = Path(path) if path else config_dir() / "grammars" / f"{domain.name}.yaml"
    data, check, lexicon, known = open_grammar(domain, path)

    def make(container, key, text, action, tid):
        return make_template(check, domain, known, container, key, text, action, tid)

    cmd_data = check.mapping(data, "commands")
    commands = {}
    for action, texts in cmd_data.items():
        if action not in domain.actions:
            check.fail(cmd_data, action, f"'{action}' is not an action of domain {domain.name}")
        if not isinstance(texts, list) or not texts:
            check.fail(cmd_data, action, f"action '{action}' needs a list of templates")
        commands[action] = tuple(make(texts, i, t, action, f"{action}/{i}") for i, t in enumerate(texts))
    for action in domain.actions:
        if action not in commands:
            check.fail(cmd_data, None, f"no templates for action '{action}'")
    other_texts = data.get("other")
    if not isinstance(other_texts, list) or not other_texts:
        check.fail(data, "other" if "other" in data else None, "'other' needs a list of templates")
    other = tuple(make(other_texts, i, t, domain.other_action, f"other/{i}")
                  for i, t in enumerate(other_texts))
    for n in (n for t in other for n in template.walk(t.node)):
        if isinstance(n, template.Pro):
            check.fail(other_texts, 0, "out-of-domain templates may not use pronouns")
    words = {}
    for k in ("connectives", "prefixes", "fillers"):
        items = data.get(k, [""])
        if not isinstance(items, list) or not all(isinstance(x, str) for x in items):
            check.fail(data, k if k in data else None, f"'{k}' must be a list of strings (\"\" allowed)")
        words[k] = tuple(items) or ("",)
    leads = check.mapping(data, "leads", required=False)
    for action, rate in leads.items():
        if action not in commands:
            check.fail(leads, action, f"'{action}' is not an action of domain {domain.name}")
        if isinstance(rate, bool) or not isinstance(rate, (int, float)) or not 0 <= rate <= 1:
            check.fail(leads, action, f"the lead rate of '{action}' must be between 0 and 1")
    if sum(leads.values()) > 1:
        check.fail(data, "leads", "the lead rates together must be at most 1")
    chains = _chains(check, domain, data, make)
    entry = check.mapping(data, "delivered", required=False)
    becomes = check.mapping(entry, "becomes", required=False) if entry else {}
    by = frozenset(check.strings(entry, "by", required=False)) if entry else frozenset()
    for action, target in becomes.items():
        if action not in domain.actions or target not in domain.actions:
            check.fail(becomes, action, f"delivered.becomes: '{action}: {target}' must name two actions of {domain.name}")
    if not by <= set(domain.actions):
        check.fail(entry, "by", f"delivered.by must list actions of {domain.name}")
    marked = [t for ts in commands.values() for t in ts if t.fetch]
    marked += [p for c in chains for p in c if isinstance(p, Template) and p.fetch]
    for t in marked:
        target = becomes.get(t.action)
        if target is None or not all(domain.allows(target, s) for s in t.slots):
            check.fail(data, "delivered" if "delivered" in data else None,
                       f"template {t.id} is marked '^' (a fetch): delivered.becomes must give"
                       f" '{t.action}' an action that carries its slots ({', '.join(t.slots)})")
    return Grammar(domain=domain, lexicon=lexicon, commands=commands, other=other,
                   leads=dict(leads), chains=chains, delivered=dict(becomes), delivered_by=by, **words)


def _chains(check, domain: Domain, data: dict, make) -> tuple:
    """The ``chains`` of a grammar file: lists whose items are ``{action: template}`` (a command)
    or a string (joining words, no slots). A pronoun must point at an earlier part of its own
    chain, since the chain is said whatever came before it."""
    items = data.get("chains", [])
    if not isinstance(items, list):
        check.fail(data, "chains", "'chains' must be a list of lists")
    kinds, out = domain.slot_kinds(), []
    for i, chain in enumerate(items):
        if not isinstance(chain, list) or sum(isinstance(p, dict) for p in chain) < 2:
            check.fail(items, i, "a chain is a list of at least two {action: template} commands and joining strings")
        parts, named = [], set()
        for j, part in enumerate(chain):
            if isinstance(part, str):
                node = _parsed(check, chain, j, part)
                if any(isinstance(n, (template.SlotNode, template.Pro)) for n in template.walk(node)):
                    check.fail(chain, j, "joining words of a chain carry no slot and no pronoun")
                parts.append(node)
                continue
            if not isinstance(part, dict) or len(part) != 1:
                check.fail(chain, j, "a chain's command is one {action: template}")
            (action, text), = part.items()
            if action not in domain.actions and action != domain.other_action:
                check.fail(chain, j, f"'{action}' is not an action of domain {domain.name}")
            t = make(part, action, text, action, f"chain/{i}.{j}")
            if not t.needs <= named:
                check.fail(chain, j, "a chain's pronoun must point at an earlier command of the chain")
            named |= {kinds[s] for s in t.slots if s in kinds}
            parts.append(t)
        out.append(tuple(parts))
    return tuple(out)
