"""The paper's separate networks: a phrase-boundary tagger, an action detector and slot
taggers (one shared, or one per action), each with a recurrent encoder of its own over
one-hot, word2vec or GloVe vectors."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from robot_nlu.nlu.bundle import BundleError, tagger_key
from robot_nlu.nlu.family import BuildParts, Family
from robot_nlu.nlu.inference import InferenceDetector, InferenceTagger
from robot_nlu.nlu.networks import SHARED, SPLIT_TAGS, SeparateNetworks


class Separate(Family):
    name = "separate"
    summary = "the paper's splitter, detector and tagger networks, each its own recurrent encoder"

    def named_by(self, settings: dict) -> bool:
        return settings.get("architecture", "separate") == "separate" and settings.get("encoder", "lstm") == "lstm"

    def build(self, parts: BuildParts) -> SeparateNetworks:
        splitter = InferenceTagger(parts.encoder("splitter", parts.network("splitter")), parts.network("splitter"),
                                   SPLIT_TAGS)
        detector = InferenceDetector(parts.encoder("detector", parts.network("detector")), parts.network("detector"))
        taggers = {key[len("tagger["):-1]: InferenceTagger(parts.encoder("tagger", state), state,
                                                           parts.vocab["slot_tags"], crf=parts.config["crf"])
                   for key, state in parts.weights.items() if key.startswith("tagger[") and key.endswith("]")}
        if not taggers:
            raise BundleError(f"{parts.folder}: the weights hold no slot tagger")
        _check_shapes(parts.featurizer, splitter, detector, taggers, len(parts.domain.labels))
        return SeparateNetworks(parts.featurizer, splitter, detector, taggers,
                                marks_referred=bool(parts.config.get("detector_marks_referred", False)), family=self.name)

    def save(self, networks: SeparateNetworks, out: Path) -> tuple[dict, dict, list]:
        any_tagger = next(iter(networks.taggers.values()))
        weights = {"splitter": networks.splitter.state, "detector": networks.detector.state,
                   **{tagger_key(k): t.state for k, t in networks.taggers.items()}}
        config = {"architecture": "separate",
                  "models": {"splitter": networks.splitter.encoder.cfg.to_dict(),
                             "detector": networks.detector.encoder.cfg.to_dict(),
                             "tagger": any_tagger.encoder.cfg.to_dict()},
                  "crf": bool(any_tagger.crf), "approach": 1 if SHARED in networks.taggers else 2}
        return weights, config, []

    def train(self, trainer, cfg):
        from robot_nlu.nlu.inference import from_modules
        from robot_nlu.nlu.rejection import OtherRejector
        curves = {}
        splitter, curves["splitter"] = trainer.train_splitter()
        detector, curves["detector"] = trainer.train_detector()
        taggers, tagger_curves = trainer.train_taggers(cfg.approach, cfg.crf)
        curves.update(tagger_curves)
        # Fitted on dev phrases: on the phrases it was trained on the detector is overconfident.
        n_act = len(trainer.domain.actions)
        dev = trainer.phrases["dev"]
        is_other = np.array([e.label == n_act for e in dev])
        rejector = OtherRejector(n_act, cfg.rejection).fit(trainer.scores(detector, dev), is_other, cfg.seed,
                                                           trainer.said_by_people("dev"))
        networks = SeparateNetworks(trainer.feat, *from_modules(splitter, detector, taggers, trainer.emb.vectors,
                                                                trainer.feat.unknown_word), family=self.name)
        return networks, rejector, curves, trainer.scores(detector, trainer.phrases.get("test", dev))


def _check_shapes(featurizer, splitter, detector, taggers, n_labels: int) -> None:
    """Every network run once on one word: weights of the wrong shape fail here, at load
    time, not on the first request. numpy's messages name no file, so the caller's does."""
    one = featurizer.features([["the"]])
    if splitter.emissions(one).shape[-1] != len(splitter.tags):
        raise ValueError("the splitter's output does not fit its tags")
    if detector(one).shape[-1] != n_labels:
        raise ValueError(f"the detector's output does not fit the domain's {n_labels} labels")
    for tagger in taggers.values():
        if tagger.emissions(one).shape[-1] != len(tagger.tags):
            raise ValueError("a slot tagger's output does not fit the slot tags")


FAMILY = Separate()
