"""The Parser: a bundle's components in order (components.PIPELINE) over one Utterance.

    text -> tokens -> spans -> each span's scores -> action or other -> slots -> references
         -> grounding -> Commands

``parse`` runs them all; the stage services and the executive run one named step at a time
(``run(utt, first, last)``) on the utterance a request describes, the evaluation runs them
from ``classify`` on gold spans. There is no second composition of the steps anywhere.
"""
from __future__ import annotations

import copy
from typing import List, Optional, Protocol, Sequence, Tuple

from robot_nlu.data.domain import Domain
from robot_nlu.data.records import Command
from robot_nlu.nlu.components import PIPELINE, Ground, Split, components_of
from robot_nlu.nlu.embeddings import Embeddings
from robot_nlu.nlu.features import Featurizer
from robot_nlu.nlu.rejection import OtherRejector
from robot_nlu.nlu.splitting import Splitter
from robot_nlu.nlu.utterance import Utterance


class PhraseParser(Protocol):
    """What the evaluator drives: ours, and the peers that share our splitter and references."""
    domain: Domain

    def read(self, text: str) -> Utterance:
        ...


class Parser:
    def __init__(self, domain: Domain, featurizer: Featurizer, pretrained: Embeddings, networks,
                 rejector: OtherRejector):
        self.domain, self.featurizer, self.pretrained = domain, featurizer, pretrained
        self.networks, self.rejector = networks, rejector
        self.components = components_of(domain, featurizer, networks, rejector)

    @property
    def backend(self) -> str:
        """How the networks run: ``onnx`` or ``numpy`` (``inference.BACKENDS``)."""
        return self.networks.backend

    @property
    def names(self) -> list[str]:
        return [c.name for c in self.components]

    def component(self, name: str):
        return self.components[self._index(name)]

    def _index(self, name: str) -> int:
        names = self.names
        if name not in names:
            raise ValueError(f"no component {name!r} (the parser's are {', '.join(names)})")
        return names.index(name)

    def replaced(self, *components) -> "Parser":
        """A parser with ``components`` in place of those of the same names (the peers' own
        action and slot models in ours); this one is unchanged."""
        other = copy.copy(self)
        other.components = list(self.components)
        for c in components:
            other.components[self._index(c.name)] = c
        return other

    # ---- configuring ----------------------------------------------------------------------
    @property
    def grounder(self):
        return self.component("ground").grounder

    def ground_in(self, arena) -> "Parser":
        """Grounds every slot value in ``arena`` (an Arena, or None for none) from now on."""
        from robot_nlu.nlu.grounding import Grounder
        return self._set(Ground(Grounder(arena, self.domain) if arena is not None else None))

    def use_splitter(self, splitter: Optional[Splitter]) -> "Parser":
        """Splits with ``splitter.split(tokens)`` (e.g. splitting.DependencySplitter) from now
        on; None: the bundle's learned splitter."""
        return self._set(Split(self.networks, splitter))

    def _set(self, component) -> "Parser":
        # A new component, not the old one changed: a parser ``replaced`` from this one keeps its own.
        self.components[self._index(component.name)] = component
        return self

    # ---- running --------------------------------------------------------------------------
    def run(self, utt: Utterance, first: str = PIPELINE[0], last: str = PIPELINE[-1]) -> Utterance:
        """``utt`` through the components from ``first`` to ``last``, both included."""
        for component in self.components[self._index(first):self._index(last) + 1]:
            utt = component(utt)
        return utt

    def read(self, text: str) -> Utterance:
        """The whole parse, every component's annotation kept."""
        return self.run(Utterance(text))

    def parse(self, text: str) -> list[Command]:
        return self.read(text).commands

    def tokens(self, text: str) -> list[str]:
        return self.run(Utterance(text), last="tokenize").tokens

    def split(self, tokens: Sequence[str]) -> List[Tuple[int, int]]:
        """Token spans of the phrases, one per command; connectives fall outside."""
        return self.run(Utterance.of(" ".join(tokens), tokens), "split", "split").offsets()

    def parse_spans(self, tokens: Sequence[str], spans: Sequence[Tuple[int, int]]) -> list[Command]:
        """The commands of phrases already cut (gold spans, or another splitter's)."""
        return self.run(Utterance.of(" ".join(tokens), tokens, spans), first="classify").commands
