"""What a team would use instead, trained on exactly our data and scored by our evaluator:
a spaCy pipeline (text classifier for the action, NER for the slots) and a CRF tagger
(sklearn-crfsuite) with a linear classifier (scikit-learn) for the action.

Both plug into our Parser in place of its detector and tagger, so splitting and reference
resolution are the same for everyone and the comparison is about action and slots.
"""
from __future__ import annotations

import random
from typing import Sequence

import numpy as np

from robot_nlu.data.iob import runs
from robot_nlu.nlu.components import FillSlots, Ground
from robot_nlu.nlu.networks import JointNetworks
from robot_nlu.nlu.parser import Parser
from robot_nlu.nlu.utterance import Span, Utterance


class _PeerDecides:
    """The peer's action for each span, in place of our detector and other-check."""
    name = "classify"

    def __init__(self, peer: "PeerParser"):
        self.peer = peer

    def __call__(self, utt: Utterance) -> Utterance:
        actions, confidences = self.peer.classify(utt.phrases()) if utt.spans else ([], [])
        for span, action, confidence in zip(utt.spans, actions, confidences):
            span.action, span.confidence = action, float(confidence)
        return utt


class _Decided:
    """Our other-check left out: the peer's classifier has its own out-of-domain label."""
    name = "check_other"

    def __call__(self, utt: Utterance) -> Utterance:
        return utt


class _PeerTags(FillSlots):
    """The peer's IOB tags for each span; the slots taken from them as ours are."""

    def __init__(self, peer: "PeerParser"):
        super().__init__(None, peer.domain)
        self.peer = peer

    def __call__(self, utt: Utterance) -> Utterance:
        for span, tags in zip(utt.spans, self.peer.tag(utt.phrases()) if utt.spans else []):
            span.tags = list(tags)
        return super().__call__(utt)


class PeerParser:
    """Our splitter, the peer's action and slot models, our reference resolution: our parser
    with the peer's components in place of classify, check_other and fill_slots."""

    name = "peer"

    def __init__(self, base: Parser):
        self.base = base
        self.domain = base.domain
        self.pipeline = base.replaced(_PeerDecides(self), _Decided(), _PeerTags(self), Ground(None))

    def read(self, text) -> Utterance:
        return self.pipeline.read(text)

    def parse(self, text):
        return self.pipeline.parse(text)

    def parse_spans(self, tokens, spans):
        return self.pipeline.parse_spans(tokens, spans)


class CrfPeer(PeerParser):
    name = "crf+logreg"

    @staticmethod
    def _features(phrase: Sequence[str]):
        out = []
        for i, w in enumerate(phrase):
            f = {"w": w, "suf3": w[-3:], "pre2": w[:2], "first": i == 0, "len": min(len(w), 8)}
            for d in (-2, -1, 1, 2):
                j = i + d
                f[f"w{d}"] = phrase[j] if 0 <= j < len(phrase) else "<s>"
            out.append(f)
        return out

    def fit(self, examples, tags: Sequence[str], seed: int = 0):
        import sklearn_crfsuite
        from sklearn.feature_extraction.text import TfidfVectorizer
        from sklearn.linear_model import LogisticRegression
        from sklearn.pipeline import make_pipeline
        self.crf = sklearn_crfsuite.CRF(algorithm="lbfgs", c1=0.05, c2=0.05, max_iterations=80)
        self.crf.fit([self._features(e.tokens) for e in examples], [[tags[t] for t in e.tags] for e in examples])
        self.clf = make_pipeline(TfidfVectorizer(ngram_range=(1, 2), token_pattern=r"[^ ]+"),
                                 LogisticRegression(max_iter=2000, C=10.0, random_state=seed))
        self.clf.fit([" ".join(e.tokens) for e in examples], [self.domain.labels[e.label] for e in examples])
        return self

    def classify(self, phrases):
        probs = self.clf.predict_proba([" ".join(p) for p in phrases])
        best = probs.argmax(1)
        return [self.clf.classes_[b] for b in best], [float(probs[i, b]) for i, b in enumerate(best)]

    def tag(self, phrases):
        return self.crf.predict([self._features(p) for p in phrases])


class SpacyPeer(PeerParser):
    name = "spacy textcat+ner"

    def fit(self, examples, tags: Sequence[str], epochs: int = 8, seed: int = 0):
        import spacy
        from spacy.tokens import Doc
        from spacy.training import Example
        spacy.util.fix_random_seed(seed)
        nlp = spacy.blank("en")
        textcat = nlp.add_pipe("textcat")
        ner = nlp.add_pipe("ner")
        for label in self.domain.labels:
            textcat.add_label(label)
        for slot in self.domain.slots:
            ner.add_label(slot)
        train = []
        for e in examples:
            doc = Doc(nlp.vocab, words=list(e.tokens))
            ents = [(doc[r.start:r.end].start_char, doc[r.start:r.end].end_char, r.name)
                    for r in runs([tags[t] for t in e.tags])]
            cats = {lab: float(lab == self.domain.labels[e.label]) for lab in self.domain.labels}
            train.append(Example.from_dict(doc, {"entities": ents, "cats": cats}))
        opt = nlp.initialize(lambda: train)
        rng = random.Random(seed)
        for _ in range(epochs):
            rng.shuffle(train)
            for i in range(0, len(train), 64):
                nlp.update(train[i:i + 64], sgd=opt, drop=0.2)
        self.nlp = nlp
        return self

    def _docs(self, phrases):
        from spacy.tokens import Doc
        return list(self.nlp.pipe(Doc(self.nlp.vocab, words=list(p) or [""]) for p in phrases))

    def classify(self, phrases):
        actions, confs = [], []
        for doc in self._docs(phrases):
            label, score = max(doc.cats.items(), key=lambda kv: kv[1])
            actions.append(label)
            confs.append(float(score))
        return actions, confs

    def tag(self, phrases):
        out = []
        for doc in self._docs(phrases):
            t = ["O"] * len(doc)
            for ent in doc.ents:
                t[ent.start] = f"B-{ent.label_}"
                for i in range(ent.start + 1, ent.end):
                    t[i] = f"I-{ent.label_}"
            out.append(t)
        return out


def phrase_level(model: PeerParser | Parser, examples, tags) -> dict:
    """Action accuracy and seqeval slot F1 with gold phrases, as the paper measured; for our
    Parser the action is the one after the `other` check."""
    from seqeval.metrics import f1_score
    phrases = [list(e.tokens) for e in examples]
    if isinstance(model, Parser) and isinstance(model.networks, JointNetworks):
        # The joint model reads phrases within an instruction: each gold phrase is one here.
        utts = [model.run(Utterance.of(" ".join(p), p, [(0, len(p))]), "classify", "fill_slots") for p in phrases]
        actions, pred = [u.spans[0].action for u in utts], [u.spans[0].tags for u in utts]
    elif isinstance(model, Parser):
        # Each phrase as the detector read it within its own instruction, not as one long list.
        nets = model.networks
        read = [list(e.detector_tokens) if nets.marks_referred else list(e.tokens) for e in examples]
        decided = Utterance("", spans=[Span(0, 0, scores=row) for row in nets.detector(model.featurizer.features(read))])
        actions = [s.action for s in model.run(decided, "check_other", "check_other").spans]
        tokens, offsets = [], []
        for p in phrases:
            offsets.append((len(tokens), len(tokens) + len(p)))
            tokens += p
        pred = nets.slot_tags(Utterance.of(" ".join(tokens), tokens, offsets), actions)
    else:
        actions, _ = model.classify(phrases)
        pred = [list(t) for t in model.tag(phrases)]
    acc = float(np.mean([a == model.domain.labels[e.label] for a, e in zip(actions, examples)]))
    gold = [[tags[t] for t in e.tags] for e in examples]
    return {"action_accuracy": acc, "slot_f1": float(f1_score(gold, pred))}
