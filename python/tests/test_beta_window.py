"""scripts/study/beta_window.py: on a controls table whose <Mmax/Mtot> below E_c is exactly
A (E_c - E0)^0.4 it gives beta = 0.4 for the true E_c and every window, another slope for a
wrong E_c, and a missing table is a one-line error with a non-zero exit."""

import subprocess
import sys


def run(source_dir, *args):
    return subprocess.run([sys.executable, str(source_dir / "scripts/study/beta_window.py"), *map(str, args)],
                          capture_output=True, text=True)


def table(path, ec=1000.0, beta=0.4):
    lines = ["# derived from criticality.json (test)",
             "control,events,largest_fraction,largest_fraction_err,second_fraction,second_fraction_err,"
             "average_mass,average_mass_err,fragments,fragments_err"]
    for e0 in (700, 800, 850, 900, 950, 980, 1020, 1100):
        m = 0.002 * (ec - e0) ** beta if e0 < ec else 0.05
        lines.append(f"{e0},10,{m!r},0,0,0,,,1,0")
    path.write_text("\n".join(lines) + "\n")


def rows(out):
    return [line.split("|")[1:-1] for line in out.splitlines()[2:]]


def test_true_critical_point_gives_the_exponent(source_dir, tmp_path):
    csv = tmp_path / "controls.csv"
    table(csv)
    done = run(source_dir, csv, "--ec", 1000, "--window", 0.1, 0.2, 0.5)
    assert done.returncode == 0, done.stderr
    got = rows(done.stdout)
    assert [r[2].strip() for r in got] == [
        "900, 950, 980", "800, 850, 900, 950, 980", "700, 800, 850, 900, 950, 980"]
    for r in got:
        assert abs(float(r[3]) - 0.4) < 1e-3


def test_a_wrong_critical_point_bends_the_line(source_dir, tmp_path):
    csv = tmp_path / "controls.csv"
    table(csv)
    done = run(source_dir, csv, "--ec", 1010, "--window", 0.5)
    assert done.returncode == 0, done.stderr
    assert float(rows(done.stdout)[0][3]) > 0.41  # nearer points look farther: a steeper slope


def test_missing_table_is_an_error(source_dir, tmp_path):
    done = run(source_dir, tmp_path / "absent.csv", "--ec", 1000)
    assert done.returncode != 0
    assert "absent.csv" in done.stderr and len(done.stderr.strip().splitlines()) == 1
