"""scripts/study/damage_structure.py on real run files: its fragments and largest piece agree
with the ones shellfrag wrote (an independent union-find over /springs/intact), an unbroken
shell is one solid piece, and a solid piece never outweighs the fragment it lies in."""

import importlib.util
import subprocess
import sys

import h5py
import numpy as np
import pytest


@pytest.fixture(scope="module")
def study(source_dir):
    spec = importlib.util.spec_from_file_location("damage_structure", source_dir / "scripts/study/damage_structure.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def runs(cli, source_dir, tmp_path_factory):
    """impact-paper at N = 2000 (E_c = 1343 J): whole at 100 J, broken at 1500 and 3000 J."""
    folder = tmp_path_factory.mktemp("runs")
    scene = source_dir / "data" / "scenes" / "impact-paper.toml"
    files = {}
    for energy in (100, 1500, 3000):
        files[energy] = folder / f"impact-{energy}.h5"
        cli("simulate", scene, "--set", "mesh.nodes=2000", "--set", "time.dt=auto", "--set", f"load.energy={energy}",
            "-o", files[energy])
    return files


def test_fragments_and_largest_piece_agree_with_the_run_file(study, runs):
    for energy, path in runs.items():
        r = study.analyse(str(path))
        with h5py.File(path, "r") as h:
            masses = h["fragments/mass"][:]
            intact = h["springs/intact"][:]
            total = h["particles/shell/mass"][:].sum()
        assert r["loading"] == "impact" and r["load"] == energy and r["nodes"] == 2000
        assert r["fragments"] == len(masses)
        assert r["largest"] == pytest.approx(masses.max() / total, rel=1e-12)
        assert r["intact"] == pytest.approx(intact.mean(), rel=1e-15)
        assert 0.0 <= r["largest_solid"] <= r["largest"] + 1e-12
        assert 0.0 <= r["whole_triangles"] <= 1.0 and 0.0 <= r["largest_intact"] <= 1.0


def test_an_unbroken_shell_is_one_solid_piece_and_a_shattered_one_is_not(study, runs):
    whole = study.analyse(str(runs[100]))
    assert whole["intact"] == 1.0 and whole["fragments"] == 1
    assert whole["whole_triangles"] == 1.0 and whole["largest_solid"] == pytest.approx(1.0, rel=1e-12)
    shattered = study.analyse(str(runs[3000]))
    assert shattered["intact"] < 0.9 and shattered["largest_solid"] < shattered["largest"]


def test_the_command_prints_the_table_and_refuses_a_file_without_connectivity(source_dir, runs, tmp_path):
    script = source_dir / "scripts/study/damage_structure.py"
    done = subprocess.run([sys.executable, script, *map(str, runs.values()), "--csv", tmp_path / "t.csv"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    rows = [line for line in done.stdout.splitlines() if line.startswith("| impact-")]
    assert [row.split(" | ")[2] for row in rows] == ["100 J", "1500 J", "3000 J"]
    assert len((tmp_path / "t.csv").read_text().splitlines()) == 4
    with h5py.File(tmp_path / "sample.h5", "w") as h:
        h.create_dataset("fragments/mass", data=np.ones(3))
    bad = subprocess.run([sys.executable, script, tmp_path / "sample.h5"], capture_output=True, text=True)
    assert bad.returncode != 0 and "sample.h5: not a shellfrag run file" in bad.stderr
    assert len(bad.stderr.strip().splitlines()) == 1
