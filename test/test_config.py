"""Domains and arenas are data; a broken file names its file, line and problem."""
import pytest

from robot_nlu.data.arena import load_arena
from robot_nlu.data.domain import load_domain
from robot_nlu.data.yamlfile import ConfigError

DATA = __import__("pathlib").Path(__file__).parent / "data"


def test_gpsr_domain_is_the_annotation_table():
    d = load_domain("gpsr")
    assert len(d.actions) == 10 and len(d.slots) == 5
    assert d.allowed_slots["take"] == ("object", "source", "destination", "person")
    assert d.labels[-1] == "other" and d.span_style == "keyword"
    assert d.iob_tags()[:3] == ("O", "B-object", "I-object")


def test_fbm3_domain_has_frames_and_spans():
    d = load_domain("fbm3")
    assert d.actions == ("MOTION", "SEARCHING", "TAKING", "PLACING", "BRINGING")
    assert d.span_style == "span" and d.other_action == "OTHER"


def test_malformed_domain_names_file_line_and_problem(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nspan_style: keyword\nslots: [object]\nactions:\n  grasp: [object, colour]\n")
    with pytest.raises(ConfigError) as err:
        load_domain(bad)
    assert err.value.line == 5 and str(bad) in str(err.value) and "colour" in str(err.value)

    broken = tmp_path / "broken.yaml"
    broken.write_text("name: x\nslots: [object\n")
    with pytest.raises(ConfigError, match=r"broken.yaml:\d+: invalid YAML"):
        load_domain(broken)


def test_default_arena_is_broad():
    a = load_arena("default")
    assert len(a.names) >= 200 and len(a.objects) >= 200 and len(a.placements) + len(a.locations) >= 100
    assert "living room" in a.rooms


def test_arena_split_gives_disjoint_vocabulary():
    train, test = load_arena("default").split(0.2, seed=1)
    assert not set(train.names) & set(test.names)
    assert not set(train.objects) & set(test.objects)
    assert not set(train.placements) & set(test.placements)


def test_malformed_arena_names_file_line_and_problem(tmp_path):
    bad = tmp_path / "arena.yaml"
    bad.write_text("names: [ann]\nrooms: [kitchen]\nplacements: [table]\nobjects:\n"
                   "  drinks: {singular: drink, items: [coke, 7]}\n")
    with pytest.raises(ConfigError) as err:
        load_arena(bad)
    assert err.value.line == 5 and "items" in err.value.problem


def test_competition_template_folder():
    a = load_arena(DATA / "competition_arena")
    assert a.names == ("adel", "angel", "axel", "charlie")
    assert a.placements == ("bed", "bedside table", "shelf", "dishwasher")
    assert a.locations == ("trashbin", "potted plant")
    assert [(c.name, c.singular, c.objects) for c in a.categories] == [
        ("drinks", "drink", ("orange juice", "red wine", "milk")), ("fruits", "fruit", ("apple", "lemon"))]


def test_competition_template_missing_file(tmp_path):
    with pytest.raises(ConfigError, match="names/names.md"):
        load_arena(tmp_path)


def test_competition_template_as_published():
    # The official layout: names in a column per kind, a location table whose header has no
    # closing pipe, objects in objects/*.md (test.md, per-test files) beside a README.
    a = load_arena(DATA / "competition_template")
    assert a.names == ("adel", "angel", "jane", "john", "jules", "simone")
    assert a.rooms == ("bedroom", "kitchen", "office", "living room")
    assert a.placements == ("bed", "bedside table", "shelf", "dishwasher", "kitchen table", "cabinet")
    assert a.locations == ("trashbin", "potted plant", "entrance", "exit")
    cats = {c.name: (c.singular, set(c.objects)) for c in a.categories}
    assert cats["drinks"] == ("drink", {"orange juice", "tropical juice", "cola", "iced tea"})
    assert cats["cleaning supplies"] == ("cleaning supply", {"cleanser", "sponge"})
    assert set(cats) == {"drinks", "cleaning supplies", "dishes", "snacks"}


def _copy_template(tmp_path):
    import shutil
    folder = tmp_path / "template"
    shutil.copytree(DATA / "competition_template", folder)
    return folder


def test_competition_template_class_without_singular(tmp_path):
    folder = _copy_template(tmp_path)
    md = folder / "objects" / "test.md"
    md.write_text(md.read_text().replace("# Class dishes (dish)", "# Class dishes"))
    line = md.read_text().splitlines().index("# Class dishes") + 1
    with pytest.raises(ConfigError, match=rf"test.md:{line}: .*singular in brackets.*'# Class drinks \(drink\)'"):
        load_arena(folder)


def test_competition_template_without_object_classes(tmp_path):
    folder = _copy_template(tmp_path)
    for md in (folder / "objects").glob("*.md"):
        if md.name != "README.md":
            md.unlink()
    with pytest.raises(ConfigError, match=r"objects:0: no markdown file here has a '# Class NAME \(singular\)'"):
        load_arena(folder)


def test_competition_template_placements_from_categories_when_none_marked(tmp_path):
    folder = _copy_template(tmp_path)
    md = folder / "maps" / "location_names.md"
    md.write_text(md.read_text().replace(" (p)", ""))
    a = load_arena(folder)
    assert a.placements == ("shelf", "kitchen table", "cabinet")
    assert "bed" in a.locations and "exit" in a.locations


def test_competition_template_without_any_placement(tmp_path):
    folder = _copy_template(tmp_path)
    md = folder / "maps" / "location_names.md"
    md.write_text("| Number | Name |\n| --- | --- |\n| 1 | door |\n")
    with pytest.raises(ConfigError, match=r"location_names.md:3: no placement: mark .* '\(p\)'"):
        load_arena(folder)


def test_competition_template_prose_with_a_pipe_is_not_a_table(tmp_path):
    folder = _copy_template(tmp_path)
    md = folder / "objects" / "test.md"
    md.write_text("Objects seen in the arena | updated each year\n\n" + md.read_text())
    assert "cleaning supplies" in {c.name for c in load_arena(folder).categories}
    md.write_text("| Objectname | Image |\n| --- | --- |\n| fork | x |\n\n" + md.read_text())
    with pytest.raises(ConfigError, match=r"test.md:1: object table before any '# Class NAME \(singular\)'"):
        load_arena(folder)
