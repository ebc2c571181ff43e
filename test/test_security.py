"""Loading a model folder someone sent must never run code: every malicious bundle is refused
with a BundleError that says which file and why, and the payload never runs."""
import json
import os
import pickle
import shutil
import subprocess
import sys
from importlib.util import find_spec

import numpy as np
import pytest
import torch
from sklearn.svm import SVC

import robot_nlu
from robot_nlu import cli
from robot_nlu.families.minilm import FILES as TRANSFORMER_FILES
from robot_nlu.nlu.bundle import (FILES, FORMAT, MANIFEST, WEIGHTS, BundleError, check_bundle,
                                  load_weights, save_weights, sha256)
from robot_nlu.nlu.rejection import METHODS, OtherRejector, RbfSvm
from robot_nlu.paths import models_dir


class Payload:
    """Unpickled, it runs a shell command: here one that leaves a marker file."""

    def __init__(self, marker):
        self.marker = str(marker)

    def __reduce__(self):
        return os.system, (f"touch {self.marker}",)


@pytest.fixture
def marker(tmp_path):
    return tmp_path / "payload_ran"


@pytest.fixture
def bundle(tmp_path):
    """A copy of the shipped GPSR default to tamper with (test_minilm tampers with a
    transformer's files)."""
    folder = tmp_path / "bundle"
    shutil.copytree(models_dir() / "gpsr", folder)
    return folder


def _manifest(folder):
    return json.loads((folder / MANIFEST).read_text())


def _write_manifest(folder, manifest):
    (folder / MANIFEST).write_text(json.dumps(manifest))


def _list_with_checksums(folder, *names):
    """What an attacker does: put the sha256 of each planted file into the manifest."""
    manifest = _manifest(folder)
    manifest["files"].update({n: sha256(folder / n) for n in names})
    _write_manifest(folder, manifest)


def test_the_payload_is_real(marker):
    # The payload does run when unpickled, so its marker staying absent below means something.
    pickle.loads(pickle.dumps(Payload(marker)))
    assert marker.exists()


def _plant(folder, name, marker):
    (folder / name).write_bytes(pickle.dumps(Payload(marker)))


def _pickle_listed_in_format_1(folder, marker):
    _plant(folder, "rejector.joblib", marker)
    _list_with_checksums(folder, "rejector.joblib")
    manifest = _manifest(folder)
    manifest["format"] = 1
    _write_manifest(folder, manifest)


def _pickle_listed_in_current_format(folder, marker):
    _plant(folder, "rejector.joblib", marker)
    _list_with_checksums(folder, "rejector.joblib")


def _pickle_as_rejector_npz(folder, marker):
    _plant(folder, "rejector.npz", marker)
    _list_with_checksums(folder, "rejector.npz")


def _object_array_in_rejector_npz(folder, marker):
    # An .npz whose array is pickled objects: numpy reads it only with allow_pickle=True.
    np.savez(folder / "rejector.npz", **{"svm.support_vectors": np.array([Payload(marker)], dtype=object)})
    _list_with_checksums(folder, "rejector.npz")


def _pickle_with_entry_deleted(folder, marker):
    _plant(folder, "rejector.joblib", marker)


def _files_key_deleted(folder, marker):
    _plant(folder, "rejector.joblib", marker)
    manifest = _manifest(folder)
    del manifest["files"]
    _write_manifest(folder, manifest)


def _unlisted_extra_file(folder, marker):
    (folder / "notes.txt").write_text("harmless, but not what the manifest lists\n")


def _manifest_is_a_list(folder, marker):
    (folder / MANIFEST).write_text(json.dumps(sorted(_manifest(folder)["files"])))


def as_format_2(folder):
    """The separate networks' bundle as format 2 wrote it: their weights in torch's weights.pt
    (format 2 had no joint architecture)."""
    shutil.rmtree(folder)
    shutil.copytree(models_dir() / "gpsr-separate", folder)
    nets = load_weights(folder / WEIGHTS)
    tensors = {k: {n: torch.from_numpy(a).half() for n, a in v.items()} for k, v in nets.items()}
    torch.save({"splitter": tensors.pop("splitter"), "detector": tensors.pop("detector"),
                "taggers": {k[len("tagger["):-1]: v for k, v in tensors.items()}}, folder / "weights.pt")
    (folder / WEIGHTS).unlink()
    manifest = _manifest(folder)
    del manifest["files"][WEIGHTS]
    manifest["format"] = 2
    _write_manifest(folder, manifest)
    _list_with_checksums(folder, "weights.pt")


def _weights_with_code(folder, marker):
    as_format_2(folder)
    torch.save({"splitter": Payload(marker)}, folder / "weights.pt")
    _list_with_checksums(folder, "weights.pt")


def _weights_as_plain_pickle(folder, marker):
    as_format_2(folder)
    _plant(folder, "weights.pt", marker)
    _list_with_checksums(folder, "weights.pt")


def _pickle_as_weights_npz(folder, marker):
    _plant(folder, WEIGHTS, marker)
    _list_with_checksums(folder, WEIGHTS)


def _object_array_in_weights_npz(folder, marker):
    np.savez(folder / WEIGHTS, **{"splitter/out.weight": np.array([Payload(marker)], dtype=object)})
    _list_with_checksums(folder, WEIGHTS)


def _weights_of_the_wrong_shape(folder, marker):
    nets = load_weights(folder / WEIGHTS)
    nets["joint"]["action.weight"] = nets["joint"]["action.weight"][:, :7]
    save_weights(folder / WEIGHTS, nets)
    _list_with_checksums(folder, WEIGHTS)


def _weights_in_a_format_2_bundle(folder, marker):
    # Format 2 held torch weights: an .npz there is an unknown file, whatever it holds.
    _list_with_checksums(folder, WEIGHTS)
    manifest = _manifest(folder)
    manifest["format"] = 2
    _write_manifest(folder, manifest)


def _path_outside_the_folder(folder, marker):
    (folder.parent / "elsewhere.json").write_text("{}")
    _list_with_checksums(folder, "../elsewhere.json")


def _listed_file_is_a_link(folder, marker):
    (folder.parent / "real.json").write_text((folder / "curves.json").read_text())
    (folder / "curves.json").unlink()
    (folder / "curves.json").symlink_to(folder.parent / "real.json")


def _rejector_not_listed(folder, marker):
    manifest = _manifest(folder)
    del manifest["files"]["rejector.json"]
    _write_manifest(folder, manifest)


def _truncated_rejector_npz(folder, marker):
    data = (folder / "rejector.npz").read_bytes()
    (folder / "rejector.npz").write_bytes(data[: len(data) // 2])  # still starts with PK
    _list_with_checksums(folder, "rejector.npz")


def _empty_weights(folder, marker):
    as_format_2(folder)
    (folder / "weights.pt").write_bytes(b"")
    _list_with_checksums(folder, "weights.pt")


MALICIOUS = {
    "pickle with matching sha, format 1": (_pickle_listed_in_format_1, r"bundle format 1.*pickle.*[Rr]etrain.*convert"),
    "pickle with matching sha, current format": (_pickle_listed_in_current_format,
                                                 r"lists 'rejector.joblib', which is no file"),
    "pickle as rejector.npz": (_pickle_as_rejector_npz, r"rejector.npz: not a .npz archive of arrays"),
    "object array in rejector.npz": (_object_array_in_rejector_npz, r"rejector.npz: not a rejector's arrays.*[Oo]bject arrays"),
    "pickle with its manifest entry deleted": (_pickle_with_entry_deleted, r"rejector.joblib: not listed in the manifest"),
    "files key deleted": (_files_key_deleted, r"manifest.json: no complete file list"),
    "unlisted extra file": (_unlisted_extra_file, r"notes.txt: not listed in the manifest"),
    "manifest is a list": (_manifest_is_a_list, r"manifest.json: a manifest is a JSON object, this is a list"),
    "weights.pt holding code": (_weights_with_code, r"weights.pt: refused by torch's safe loader.*posix.system.*could run code"),
    "weights.pt a plain pickle": (_weights_as_plain_pickle, r"weights.pt: refused by torch's safe loader.*could run code"),
    "a path outside the folder": (_path_outside_the_folder, r"lists '../elsewhere.json', which is no file"),
    "a listed file that is a link": (_listed_file_is_a_link, r"curves.json: not a plain file"),
    "rejector not listed": (_rejector_not_listed, r"no complete file list \(rejector.json is not listed\)"),
    "truncated rejector.npz": (_truncated_rejector_npz, r"rejector.npz"),
    "empty weights.pt": (_empty_weights, r"weights.pt: not readable as torch weights"),
    "pickle as weights.npz": (_pickle_as_weights_npz, r"weights.npz: not a .npz archive of arrays"),
    "object array in weights.npz": (_object_array_in_weights_npz, r"weights.npz: not a bundle's weights.*[Oo]bject arrays"),
    "weights of the wrong shape": (_weights_of_the_wrong_shape, r"cannot build the models"),
    "weights.npz in a format-2 bundle": (_weights_in_a_format_2_bundle, r"lists 'weights.npz', which is no file of a format-2"),
}


@pytest.mark.parametrize("case", list(MALICIOUS))
def test_malicious_bundle_is_refused_and_runs_nothing(case, bundle, marker, tmp_path, capsys):
    plant, message = MALICIOUS[case]
    plant(bundle, marker)
    with pytest.raises(BundleError, match=message):
        robot_nlu.open(bundle)
    assert not marker.exists()
    # The command line says the same, as one line, with no traceback.
    src = tmp_path / "in.txt"
    src.write_text("hi\n")
    assert cli.main(["parse", "--model", str(bundle), "--input", str(src)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("robot_nlu: error: ") and "Traceback" not in captured.err
    assert len(captured.err.strip().splitlines()) == 1
    assert not marker.exists()


@pytest.mark.parametrize("case", ["pickle with matching sha, format 1", "pickle with its manifest entry deleted",
                                  "weights.pt holding code"])
def test_the_issue_reproduction_runs_no_code(case, bundle, marker):
    # `echo hi | python -m robot_nlu parse --model DIR`, as the issue ran it.
    MALICIOUS[case][0](bundle, marker)
    run = subprocess.run([sys.executable, "-m", "robot_nlu", "parse", "--model", str(bundle)],
                         input=b"hi\n", capture_output=True, timeout=120)
    assert run.returncode == 2, run.stderr
    assert b"robot_nlu: error: " in run.stderr and b"Traceback" not in run.stderr
    assert not marker.exists()


def test_shipped_bundles_hold_no_pickle_and_pass_the_check():
    shipped = sorted(p.name for p in models_dir().iterdir() if p.is_dir())
    assert {"gpsr", "fbm3", "gpsr-separate", "fbm3-separate"} <= set(shipped)
    for name in shipped:
        folder = models_dir() / name
        manifest = check_bundle(folder)
        assert manifest["format"] == FORMAT == 3
        transformer = json.loads((folder / "config.json").read_text()).get("encoder") == "minilm"
        files = set(FILES) | (set(TRANSFORMER_FILES) if transformer else set())
        assert set(manifest["files"]) == files
        assert {p.name for p in folder.iterdir()} == files | {MANIFEST}
        assert "converted" not in manifest  # trained as format 3, not converted from an older one
        for arrays_file in ("rejector.npz", WEIGHTS):
            with np.load(folder / arrays_file, allow_pickle=False) as arrays:
                assert all(arrays[k].dtype.kind == "f" for k in arrays.files)
        if transformer and find_spec("onnx"):
            import onnx
            graph = onnx.load(str(folder / "transformer.onnx")).graph
            # standard operators only: nothing that would need a library of custom code
            assert {n.domain for n in graph.node} == {""}


def test_a_format_2_bundle_still_parses_the_same(bundle):
    text = "go to the kitchen, find the apple and bring it to mary"
    expected = [c.to_json() for c in robot_nlu.open(models_dir() / "gpsr-separate").parse(text)]
    as_format_2(bundle)
    assert [c.to_json() for c in robot_nlu.open(bundle).parse(text)] == expected


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("n_features", [1, 3])
def test_numpy_svm_is_sklearns(seed, n_features):
    rng = np.random.default_rng(seed)
    x = rng.normal(size=(300, n_features)) * rng.uniform(0.5, 5)
    y = (x.sum(1) + rng.normal(size=len(x)) > 0.5).astype(int)
    svc = SVC(kernel="rbf", C=1.0, gamma="scale", class_weight="balanced", random_state=seed).fit(x, y)
    ours = RbfSvm.from_sklearn(svc)
    test = np.vstack([rng.normal(size=(2000, n_features)) * 3, svc.support_vectors_])
    np.testing.assert_allclose(ours.decision_function(test), svc.decision_function(test), rtol=1e-9, atol=1e-9)
    assert (ours.predict(test) == svc.predict(test)).all()


@pytest.mark.parametrize("method", ["auto", "svm", "svm_scores", "class"])
def test_rejector_round_trips_through_json_and_npz(method, tmp_path):
    rng = np.random.default_rng(4)
    scores = rng.normal(size=(400, 6)) * 3
    is_other = scores[:, 5] > scores[:, :5].max(1) - 0.5
    rejector = OtherRejector(5, method).fit(scores, is_other, seed=1)
    assert rejector.save(tmp_path) == ["rejector.json", "rejector.npz"]
    again = OtherRejector.load(tmp_path)
    assert again.method == rejector.method and again.n_actions == 5
    fresh = rng.normal(size=(1000, 6)) * 3
    for m in METHODS:
        assert (again.reject(fresh, m) == rejector.reject(fresh, m)).all()


def test_a_rejector_file_that_does_not_fit_is_a_clear_error(tmp_path):
    rng = np.random.default_rng(5)
    scores = rng.normal(size=(200, 4))
    OtherRejector(3, "svm").fit(scores, scores[:, 3] > 0.5).save(tmp_path)
    np.savez(tmp_path / "rejector.npz", **{"svm.support_vectors": np.zeros((4, 2)), "svm.dual_coef": np.zeros(4),
                                           "svm_scores.support_vectors": np.zeros((4, 3)),
                                           "svm_scores.dual_coef": np.zeros(4)})
    with pytest.raises(ValueError, match=r"rejector.npz: .*do not fit 1 features"):
        OtherRejector.load(tmp_path)


def test_training_into_a_folder_of_other_files_is_refused_before_it_starts(tmp_path):
    from robot_nlu.nlu.bundle import check_output_folder
    (tmp_path / "notes.txt").write_text("my notes")
    with pytest.raises(ValueError, match="notes.txt, which no bundle holds"):
        check_output_folder(tmp_path)
    check_output_folder(tmp_path / "new")              # a new folder is fine
    check_output_folder(models_dir() / "gpsr")         # so is an old bundle's


def test_recurrent_weights_of_the_wrong_shape_are_a_bundle_error_on_every_backend(bundle):
    nets = load_weights(bundle / WEIGHTS)
    for name in ("encoder.rnn.weight_hh_l1", "encoder.rnn.weight_hh_l1_reverse"):
        nets["joint"][name] = nets["joint"][name][:, :-1]
    save_weights(bundle / WEIGHTS, nets)
    _list_with_checksums(bundle, WEIGHTS)
    for backend in ("numpy", "auto"):
        with pytest.raises(BundleError, match="cannot build the models"):
            robot_nlu.open(bundle, backend=backend)
