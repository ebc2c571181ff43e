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
from robot_nlu.data.records import Command
from robot_nlu.data.references import resolve
from robot_nlu.nlu.parser import JointParser, Parser, slots_from_tags


class PeerParser:
    """Our splitter, the peer's action and slot models, our reference resolution."""

    name = "peer"

    def __init__(self, base: Parser):
        self.base = base
        self.domain = base.domain

    def tokens(self, text):
        return self.base.tokens(text)

    def split(self, tokens):
        return self.base.split(tokens)

    def parse_tokens(self, tokens) -> list[Command]:
        return self.parse_spans(tokens, self.base.split(tokens))

    def parse_spans(self, tokens, spans) -> list[Command]:
        phrases = [list(tokens[a:b]) for a, b in spans]
        actions, confidences = self.classify(phrases)
        tags = self.tag(phrases)
        commands, mentions = [], []
        for phrase, action, conf, t in zip(phrases, actions, confidences, tags):
            allowed = set(self.domain.allowed_slots.get(action, ()))
            found = slots_from_tags(phrase, t)
            commands.append(Command(action, [s for s in found if s.name in allowed], " ".join(phrase), conf))
            mentions.append([s for s in found if s.name not in allowed])
        return resolve(commands, self.domain, mentions)

    def parse(self, text):
        return self.parse_tokens(self.tokens(text))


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
    if isinstance(model, JointParser):
        # The joint model reads phrases within an instruction: each gold phrase is one here.
        actions = [model.check_other(model.detector_scores([p]))[0].action for p in phrases]
        pred = [model.phrase_tags([p], [a])[0] for p, a in zip(phrases, actions)]
    elif isinstance(model, Parser):
        # Each phrase as the detector read it within its own instruction, not as one long list.
        read = [list(e.detector_tokens) if model.marks_referred else list(e.tokens) for e in examples]
        actions = [d.action for d in model.check_other(model.detector_scores(read))]
        pred = model.phrase_tags(phrases, actions)
    else:
        actions, _ = model.classify(phrases)
        pred = [list(t) for t in model.tag(phrases)]
    acc = float(np.mean([a == model.domain.labels[e.label] for a, e in zip(actions, examples)]))
    gold = [[tags[t] for t in e.tags] for e in examples]
    return {"action_accuracy": acc, "slot_f1": float(f1_score(gold, pred))}
