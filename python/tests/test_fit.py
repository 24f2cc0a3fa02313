"""shellfrag.fit against the command's JSON on Clauset, Shalizi and Newman's example files, and
its checks of bad input."""

import json
import math

import numpy as np
import pytest

import shellfrag

ROW_FIELDS = ["n", "n_tail", "tau", "tau_err", "tau_low", "tau_high", "xmin", "xmax", "ks", "p_value", "m0",
              "m0_err", "log_likelihood", "error"]


def clauset(source_dir, name):
    return source_dir / "tests" / "data" / "clauset-examples" / name


@pytest.mark.parametrize("name", ["continuous_data.txt", "discrete_data.txt"])
def test_fit_gives_the_numbers_of_the_commands_json(cli, source_dir, name):
    path = clauset(source_dir, name)
    options = dict(bootstrap=40, gof=40, seed=7)
    cli_json = json.loads(cli("fit", "--json", "--bootstrap", 40, "--gof", 40, "--seed", 7, path))
    result = shellfrag.fit(path, **options)
    assert [r.method for r in result.rows] == [f["method"] for f in cli_json["fits"]]
    for row, expected in zip(result.rows, cli_json["fits"]):
        assert expected["kind"] == result.kind
        for field in ROW_FIELDS:
            # JSON numbers are shortest round-trip decimals: equal means the same double.
            assert getattr(row, field) == expected[field], f"{row.method}.{field}"
    assert cli_json["fits"][0]["xmin_scan"] == result.xmin_scan
    assert cli_json["fits"][0]["bootstrap_failed"] == result.bootstrap["failed"]
    vuong = [v for v in cli_json["vuong"] if "alternative" in v]
    refused = [v["error"] for v in cli_json["vuong"] if "error" in v]
    assert len(vuong) == len(result.vuong) and len(vuong) + len(refused) > 0
    assert refused == ([result.vuong_error] if result.vuong_error else [])
    for ours, theirs in zip(result.vuong, vuong):
        for key in ["alternative", "nested", "log_likelihood_ratio", "normalised_ratio", "p_value", "p_value_chi2",
                    "favoured"]:
            assert ours[key] == theirs[key], key
    moments = cli_json["moments"]["events"][0]
    for key in ["fragments", "total_mass", "M1", "M2", "average_mass", "mmax_over_total", "m2nd_over_total"]:
        assert result.moments[key] == moments[key], key
    bins = cli_json["log_bins"][0]["bins"]
    assert result.log_bins["F"].tolist() == [b["F"] for b in bins]
    assert result.log_bins["count"].tolist() == [b["count"] for b in bins]


def test_an_array_gives_the_published_fit_and_threads_do_not_change_it(source_dir):
    masses = np.loadtxt(clauset(source_dir, "continuous_data.txt"))
    one = shellfrag.fit(masses, bootstrap=20, gof=0, threads=1)
    two = shellfrag.fit(masses, bootstrap=20, gof=0, threads=2)
    assert one.rows == two.rows and one.vuong == two.vuong
    # Clauset's plfit: alpha = 2.53282, xmin = 1.43628 (tests/data/clauset-examples/README.md).
    assert one.tau == pytest.approx(2.53282, abs=5e-5)
    assert one.xmin == pytest.approx(1.43628, rel=1e-5)
    assert one.kind == "continuous" and one.p_value is None
    assert one.tau_low < one.tau < one.tau_high


def test_a_fixed_xmin_and_the_least_squares_range_are_used():
    rng = np.random.default_rng(3)
    masses = (1 - rng.random(4000)) ** (-1 / 1.5)  # p(m) ~ m^-2.5 above 1
    result = shellfrag.fit(masses, xmin=2.0, bootstrap=0, gof=0, ls_range=(3.0, 100.0))
    assert result.xmin == 2.0 and result.tau == pytest.approx(2.5, abs=0.1)
    line = result.row("ls_logbin")
    assert line.error is None and line.xmin >= 2.0 and line.xmax <= 200.0
    assert result.row("mle_bounded").xmax == pytest.approx(masses.max())


@pytest.mark.parametrize(
    "masses, options, message",
    [
        ([1.0, -2.0, 3.0], {}, "masses[1] = -2: must be finite and > 0"),
        ([1.0, float("nan")], {}, "masses[1] = nan: must be finite and > 0"),
        ([], {}, "masses: the sample is empty"),
        ([[1.0, 2.0]], {}, "masses: expected a 1-D array, got 2-D"),
        ([1.0, 2.0, 3.0], {"confidence": 2.0}, "confidence 2 must lie in (0, 1)"),
        ([1.0, 2.0, 3.0], {"total_mass": 1.0}, "masses: total_mass 1 is below the sum of the masses 6"),
        ([1.0, 2.0, 3.0], {}, "masses: "),  # too few for a fit: the estimator says so
    ],
)
def test_bad_input_raises_input_error_with_the_one_line_message(masses, options, message):
    with pytest.raises(shellfrag.InputError) as caught:
        shellfrag.fit(masses, bootstrap=0, gof=0, **options)
    assert str(caught.value).startswith(message)
    assert "\n" not in str(caught.value)
    assert isinstance(caught.value, shellfrag.Error) and isinstance(caught.value, RuntimeError)


def test_a_missing_file_is_named(tmp_path):
    with pytest.raises(shellfrag.InputError, match="no-such.txt"):
        shellfrag.fit(tmp_path / "no-such.txt")


def test_log_bins_count_every_mass_once():
    masses = np.arange(1.0, 1001.0)
    bins = shellfrag.log_bins(masses, bins_per_decade=4)
    assert bins["count"].sum() == 1000
    widths = bins["upper"] - bins["lower"]
    assert np.allclose(bins["F"], bins["count"] / (1000 * widths))
    assert math.isclose(bins["upper"][0] / bins["lower"][0], 10 ** 0.25)
