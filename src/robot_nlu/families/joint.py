"""One recurrent encoder over the whole instruction (one-hot, word2vec or GloVe vectors) and
three heads on its states: phrase boundaries, each phrase's action, its slots."""
from __future__ import annotations

from pathlib import Path
from typing import Optional

import numpy as np

from robot_nlu.nlu.bundle import BundleError
from robot_nlu.nlu.family import BuildParts, Family, member_keys
from robot_nlu.nlu.inference import InferenceEnsemble, InferenceJoint
from robot_nlu.nlu.networks import SPLIT_TAGS, JointNetworks


class Joint(Family):
    name = "joint"
    summary = "one recurrent encoder over the instruction, three heads"

    def named_by(self, settings: dict) -> bool:
        return settings.get("architecture") == "joint" and settings.get("encoder", "lstm") == "lstm"

    members = True   # ``training.members``: it averages several of its networks

    def check(self, cfg) -> Optional[str]:
        if cfg.approach != 1 or cfg.crf:
            return "the joint heads have one slot head (approach 1) without a CRF"
        return super().check(cfg)

    def encoder(self, parts: BuildParts, state: dict):
        """The runtime encoder under the heads: the config's recurrent one."""
        return parts.encoder("encoder", state)

    def build(self, parts: BuildParts) -> JointNetworks:
        count = parts.config.get("members", 1)
        problem = self.members_problem(count)
        if problem:
            raise BundleError(f"{parts.folder}/config.json: members {problem}")
        # Weights of members the config does not count would go unused, and the other-check
        # was calibrated on all of them: the bundle is not what was trained.
        held = {key for key in parts.weights if key == "joint" or key.startswith("joint.")}
        if held - set(member_keys(count)):
            raise BundleError(f"{parts.folder}/config.json: members {count}, but the weights hold {len(held)} "
                              "joint networks")
        members = [self.member(parts, key) for key in member_keys(count)]
        for one in members:
            _check_joint_shapes(parts.featurizer, one, len(parts.domain.labels))
        joint = members[0] if count == 1 else InferenceEnsemble(members)
        return JointNetworks(parts.featurizer, joint, family=self.name)

    def member(self, parts: BuildParts, key: str) -> InferenceJoint:
        state = parts.network(key)
        return InferenceJoint(self.encoder(parts, state), state, SPLIT_TAGS, parts.vocab["slot_tags"])

    def save(self, networks: JointNetworks, out: Path) -> tuple[dict, dict, list]:
        joint = networks.joint
        members = joint.members if isinstance(joint, InferenceEnsemble) else [joint]
        config = {"architecture": "joint", "models": {"encoder": joint.encoder.cfg.to_dict()}, "crf": False,
                  "approach": 1, "encoder": "lstm", "members": len(members)}
        return {key: m.state for key, m in zip(member_keys(len(members)), members)}, config, []

    def export(self, model, trainer) -> InferenceJoint:
        """What parsing runs of a trained ``models.JointModel``."""
        from robot_nlu.nlu.inference import joint_from_module
        return joint_from_module(model, trainer.emb.vectors, trainer.feat.unknown_word)

    def calibration_scores(self, trainer, model, joint: InferenceJoint, examples) -> np.ndarray:
        """Raw action scores of the examples' gold spans, as the rejector is fitted on them:
        the recurrent networks ship as they were trained (float16 storage aside)."""
        return trainer.joint_outputs(model, examples)[1]

    def train(self, trainer, cfg):
        from robot_nlu.nlu.rejection import OtherRejector
        count = cfg.training.members
        trained = [trainer.train_joint(member=k) for k in range(count)]
        n_act = len(trainer.domain.actions)
        dev, test = trainer.joint_set("dev"), trainer.joint_set("test" if "test" in trainer.splits else "dev")
        exported = [self.export(model, trainer) for model, _ in trained]
        joint = exported[0] if count == 1 else InferenceEnsemble(exported)

        def scores(examples):
            # What the parser reads: the members' raw scores averaged (as InferenceEnsemble does).
            return np.mean([self.calibration_scores(trainer, model, one, examples)
                            for (model, _), one in zip(trained, exported)], axis=0)
        is_other = np.array([x == n_act for e in dev for x in e.labels])
        rejector = OtherRejector(n_act, cfg.rejection).fit(scores(dev), is_other, cfg.seed,
                                                           trainer.said_by_people("dev"))
        networks = JointNetworks(trainer.feat, joint, family=self.name)
        curves = {key: curve for key, (_, curve) in zip(member_keys(count), trained)}
        return networks, rejector, curves, scores(test)


def _check_joint_shapes(featurizer, joint, n_labels: int) -> None:
    """Every head run once on one word: weights of the wrong shape fail at load time."""
    one = joint.encode(featurizer.features([["the"]]))[0]
    if joint.action_scores(one, [(0, 1)]).shape[-1] != n_labels or \
            len(joint.slot_tags_of(one, [(0, 1)])[0]) != 1 or len(joint.boundaries(one, 1)) != 1:
        raise ValueError("the joint network's heads do not fit the domain's labels and tags")


FAMILY = Joint()
