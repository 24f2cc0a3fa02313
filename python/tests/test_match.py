"""shellfrag.match against the command on the same experiment (the same matched load, the same
match.json numbers, and no run done twice: Python's match reuses the command's runs), and its
errors."""

import json

import pytest

import shellfrag

NODES = 400


@pytest.fixture(scope="module")
def experiment(cli, source_dir, tmp_path_factory):
    """Two eggs of impact-small at 900 J (N = 400), rendered and scanned."""
    d = tmp_path_factory.mktemp("experiment")
    scene = source_dir / "data" / "scenes" / "impact-small.toml"
    pages = []
    for seed in (101, 102):
        cli("simulate", scene, "-o", d / f"egg{seed}.h5", "--seed", seed, "--set", f"mesh.nodes={NODES}",
            "--set", "load.energy=900", "--threads", 1)
        cli("render-scan", d / f"egg{seed}.h5", "-o", d / f"egg{seed}.png", "--dpi", 150, "--page", "fit")
        pages.append(d / f"egg{seed}.png")
    cli("scan", *pages, "--no-fill-holes", "--dust", 20, "--loading", "impact", "-o", d / "experiment.h5")
    return d / "experiment.h5"


def test_match_gives_the_commands_answer_and_reruns_nothing(cli, source_dir, experiment, tmp_path):
    scene = source_dir / "data" / "scenes" / "impact-small.toml"
    cli("match", experiment, scene, "-o", tmp_path, "--set", f"mesh.nodes={NODES}", "--range", "200:6000",
        "--points", 5, "--refine", 1, "--seeds", 2)
    theirs = json.loads((tmp_path / "match.json").read_text())
    m = shellfrag.match(experiment, scene, tmp_path, load_range=(200, 6000), points=5, refine=1, seeds=2,
                        **{"mesh.nodes": NODES})
    assert m.runs_now == 0 and m.runs == theirs["runs"]  # every run was the command's
    assert m.value == theirs["matched"]["value"]
    assert (m.low, m.high) == (theirs["matched"]["low"], theirs["matched"]["high"])
    assert m.parameter == "energy" and m.unit == "J" and m.objective == "fragment_count"
    assert m.identifiable == theirs["matched"]["identifiable"]
    assert m.low <= m.value <= m.high
    assert [e["load"] for e in m.evaluations] == [e["load"] for e in theirs["evaluations"]]
    first = m.evaluations[0]["objectives"]["fragment_count"]
    assert first["misfit"] == theirs["evaluations"][0]["objectives"]["fragment_count"]["misfit"]
    ours = json.loads((tmp_path / "match.json").read_text())  # Python rewrote the record
    assert ours["command"].startswith("python: shellfrag.match(")
    assert ours["matched"] == theirs["matched"]


def test_match_refuses_with_the_commands_messages(source_dir, experiment, tmp_path):
    pressure = source_dir / "data" / "scenes" / "pressure-small.toml"
    with pytest.raises(shellfrag.InputError, match="an impact experiment cannot be matched by"):
        shellfrag.match(experiment, pressure, tmp_path)
    impact = source_dir / "data" / "scenes" / "impact-small.toml"
    with pytest.raises(shellfrag.UsageError, match="objective chi2: must be one of"):
        shellfrag.match(experiment, impact, tmp_path, objective="chi2")
    with pytest.raises(shellfrag.UsageError, match="^seeds 1: must be in"):  # its keyword, not the flag
        shellfrag.match(experiment, impact, tmp_path, seeds=1)
    with pytest.raises(shellfrag.UsageError, match="^points 2: must be in"):
        shellfrag.match(experiment, impact, tmp_path, points=2)
    with pytest.raises(shellfrag.UsageError, match="needs 0 < low < high"):
        shellfrag.match(experiment, impact, tmp_path, load_range=(5, 1))
    assert not (tmp_path / "match.json").exists()
