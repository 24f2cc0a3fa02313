"""The README's Python example redraws the report's F(m) figure: its bins are report.json's."""

import json
import subprocess
import sys

import pytest


def test_the_example_draws_the_reports_mass_distribution(cli, source_dir, tmp_path, python_env):
    pytest.importorskip("matplotlib", reason="python3-matplotlib draws the example's figure")
    scans = source_dir / "data" / "scans"
    cli("scan", scans / "egg-1.png", scans / "egg-2.png", "--no-fill-holes", "--dust", 20, "-o", tmp_path / "e.h5")
    cli("simulate", source_dir / "data" / "scenes" / "impact-small.toml", "-o", tmp_path / "run.h5")
    cli("report", "--experiment", tmp_path / "e.h5", "--model", tmp_path / "run.h5", "-o", tmp_path / "report",
        "--bootstrap", 0, "--gof", 0, "--permutations", 9)
    example = source_dir / "python" / "examples" / "mass_distribution.py"
    done = subprocess.run([sys.executable, str(example), str(tmp_path / "e.h5"), str(tmp_path / "run.h5"),
                           "-o", str(tmp_path / "F.png"), "--json", str(tmp_path / "bins.json")],
                          capture_output=True, text=True, env=python_env)
    assert done.returncode == 0, done.stderr
    assert "experiment:" in done.stdout and "tau = " in done.stdout
    assert (tmp_path / "F.png").stat().st_size > 10000
    report = json.loads((tmp_path / "report" / "report.json").read_text())["numbers"]["mass-distribution"]
    ours = json.loads((tmp_path / "bins.json").read_text())
    assert ours["common_lower_edge"] == report["common_lower_edge"]
    assert len(ours["samples"]) == len(report["samples"]) == 2
    for mine, theirs in zip(ours["samples"], report["samples"]):
        assert mine["event_mass"] == theirs["event_mass"]
        assert mine["bins"] == theirs["bins"]  # the same doubles, bin for bin
