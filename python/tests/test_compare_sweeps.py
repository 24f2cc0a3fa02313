"""scripts/study/compare_sweeps.py on real run files: a sweep compared with a copy of itself has
no paired difference and the same work; a folder whose whole shells stand where broken ones
were is told apart at that load; folders without a common run are a one-line error."""

import shutil
import subprocess
import sys

import pytest


def compare(source_dir, a, b):
    return subprocess.run([sys.executable, str(source_dir / "scripts/study/compare_sweeps.py"), str(a), str(b)],
                          capture_output=True, text=True)


def table(out):
    """{load: cells} of the printed table."""
    rows = [line.split("|")[1:-1] for line in out.splitlines() if line.startswith("| energy-")]
    return {cells[0].strip(): [c.strip() for c in cells] for cells in rows}


@pytest.fixture(scope="module")
def sweep(cli, source_dir, tmp_path_factory):
    """impact-paper at N = 400: whole at 100 J, broken at 1500 J (a seventh of it the largest piece), seeds 1 and 2."""
    folder = tmp_path_factory.mktemp("a")
    scene = source_dir / "data" / "scenes" / "impact-paper.toml"
    for energy in (100, 1500):
        for seed in (1, 2):
            cli("simulate", scene, "--set", "mesh.nodes=400", "--set", "time.dt=auto", "--set",
                f"load.energy={energy}", "--seed", seed, "-o", folder / f"energy-{energy}_seed-{seed}.h5")
    return folder


def test_a_copy_has_no_difference(source_dir, sweep, tmp_path):
    copy = tmp_path / "b"
    shutil.copytree(sweep, copy)
    done = compare(source_dir, sweep, copy)
    assert done.returncode == 0, done.stderr
    rows = table(done.stdout)
    assert set(rows) == {"energy-100", "energy-1500"}
    assert rows["energy-100"][2] == rows["energy-100"][3] == "1.000 +- 0.000"
    for cells in rows.values():
        assert cells[1] == "2"
        assert cells[4] == "+0.000 +- 0.000"
        assert cells[5] == cells[6] and cells[7] == "+0.000 +- 0.000" and cells[9] == cells[10]
    assert "beyond 2 standard errors at 0 of them" in done.stdout
    assert "steps B / A = 1.000" in done.stdout


def test_whole_shells_in_place_of_broken_ones_differ(source_dir, sweep, tmp_path):
    other = tmp_path / "b"
    shutil.copytree(sweep, other)
    for seed in (1, 2):  # B's 1500 J runs are the 100 J ones: the shell stays whole
        shutil.copy(sweep / f"energy-100_seed-{seed}.h5", other / f"energy-1500_seed-{seed}.h5")
    done = compare(source_dir, sweep, other)
    assert done.returncode == 0, done.stderr
    broken = table(done.stdout)["energy-1500"]
    assert broken[3] == "1.000 +- 0.000"
    assert float(broken[4].split()[0]) > 0.5  # B - A: the largest piece grows from a fraction to all
    assert float(broken[7].split()[0]) < -0.5  # far fewer pieces
    assert float(broken[8]) < 0.05  # the masses are not one distribution
    assert "beyond 2 standard errors at 1 of them" in done.stdout


def test_folders_without_a_common_run_are_an_error(source_dir, sweep, tmp_path):
    (tmp_path / "empty").mkdir()
    done = compare(source_dir, sweep, tmp_path / "empty")
    assert done.returncode != 0
    assert "no run file" in done.stderr and len(done.stderr.strip().splitlines()) == 1
    done = compare(source_dir, sweep, tmp_path / "absent")
    assert done.returncode != 0 and "not a folder" in done.stderr
