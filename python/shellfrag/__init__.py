"""shellfrag: the physics of breaking shells, from Python.

The same C++ libraries as the command ``shellfrag`` (Wittel, Kun, Herrmann and Kroeplin,
"Break-up of shells under explosion and impact", Phys. Rev. E 71, 016108, 2005):

- ``fit(masses)``: every estimator of the mass exponent tau, the numbers of
  ``shellfrag fit --json`` for the same options and seed;
- ``scan(image)``: the fragment table of one scanned image, as ``shellfrag scan``;
- ``simulate(scene)``: one discrete-element run of a scene, as ``shellfrag simulate``
  (the same bits for the same scene and seed), optionally writing its run file;
- ``match(experiment, scene, output)``: the load of a scene whose broken shells match an
  experiment's, with its interval, as ``shellfrag match`` (the same runs and match.json);
- ``read_sample(path)``, ``read_run(path)``, ``read_experiment(path)``: our files as numpy
  arrays.

Settings are the keys of the scene and scan TOML files, given as keyword arguments, as nested
dicts or with dotted names::

    shellfrag.simulate("data/scenes/impact-small.toml", load={"energy": 800.0}, seed=3)
    shellfrag.simulate("data/scenes/impact-small.toml", **{"load.energy": 800.0})
    shellfrag.scan("egg.png", dust=20, threshold={"method": "fixed", "value": 128})

Errors are ``shellfrag.Error`` (a ``RuntimeError``) and its subclasses ``InputError``,
``UsageError`` and ``NumericalError``, with the command's one-line messages. Long calls release
the GIL, so runs can proceed in threads.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core
from ._core import Error, InputError, NumericalError, UsageError

__version__ = _core.__version__
__all__ = [
    "Error",
    "InputError",
    "NumericalError",
    "UsageError",
    "FitRow",
    "FitResult",
    "ScanResult",
    "Run",
    "Match",
    "fit",
    "match",
    "log_bins",
    "scan",
    "simulate",
    "read_sample",
    "read_run",
    "read_experiment",
]

PathLike = Union[str, "os.PathLike[str]"]


def _toml_value(value: Any, key: str) -> str:
    """One setting as TOML text (the syntax of the command's --set KEY=VALUE)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        x = float(value)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)
    if isinstance(value, (str, os.PathLike)):
        return json.dumps(os.fspath(value))  # a TOML basic string: JSON's escapes
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v, key) for v in value) + "]"
    raise UsageError(f"{key}: cannot be given as {type(value).__name__} (use a number, bool, str or list)")


def _assignments(settings: Mapping[str, Any], prefix: str = "") -> list:
    """Keyword settings (nested dicts or dotted names) as "key=value" overrides."""
    out = []
    for name, value in settings.items():
        key = f"{prefix}{name}"
        if isinstance(value, Mapping):
            out.extend(_assignments(value, key + "."))
        else:
            out.append(f"{key}={_toml_value(value, key)}")
    return out


def _nan_to_none(x: float) -> Optional[float]:
    return None if isinstance(x, float) and math.isnan(x) else x


@dataclasses.dataclass(frozen=True)
class FitRow:
    """One estimator's row of the fit table (None where a method has no such number).

    method: "mle" (maximum likelihood, xmin by KS), "mle_bounded" (truncated at xmax),
    "mle_cutoff" (m^-tau exp(-m/m0)), "ls_logbin" (least-squares line through F(m)).
    error: why a secondary method gave no result (the other rows stand).
    """

    method: str
    n: int
    n_tail: int
    tau: Optional[float]
    tau_err: Optional[float]
    tau_low: Optional[float]
    tau_high: Optional[float]
    xmin: Optional[float]
    xmax: Optional[float]
    ks: Optional[float]
    p_value: Optional[float]
    m0: Optional[float]
    m0_err: Optional[float]
    log_likelihood: Optional[float]
    error: Optional[str]


@dataclasses.dataclass(frozen=True)
class FitResult:
    """Every estimator of tau on one sample (``shellfrag fit`` for one sample).

    tau, tau_err, xmin, tau_low, tau_high, p_value: the maximum-likelihood row ("mle").
    rows: every estimator (FitRow), mle first. vuong: likelihood-ratio tests of the power
    law against other tails above xmin (dicts; R > 0 favours the power law; None where a
    number does not apply), or vuong_error saying why they were not run. moments: the paper's
    M2/M1, Mmax/Mtot, M2nd/Mtot of the sample as one event. log_bins: F(m) on log bins
    (numpy arrays lower, upper, centre, count, F, error).
    """

    kind: str
    n: int
    tau: float
    tau_err: float
    xmin: float
    tau_low: Optional[float]
    tau_high: Optional[float]
    p_value: Optional[float]
    rows: list
    vuong: list
    vuong_error: Optional[str]
    moments: dict
    log_bins: dict
    bootstrap: dict
    gof: dict
    xmin_scan: str
    seed: int

    def row(self, method: str) -> FitRow:
        """The row of one estimator ("mle", "mle_bounded", "mle_cutoff", "ls_logbin")."""
        for r in self.rows:
            if r.method == method:
                return r
        raise KeyError(method)


def _masses_of(masses: Any, total_mass: Optional[float], group: str, column: str):
    """(masses array, total mass, name for messages) from an array, a sample, or a file path."""
    if isinstance(masses, (str, os.PathLike)):
        sample = read_sample(masses, group=group, column=column)
        return sample["masses"], sample["total_mass"] if total_mass is None else total_mass, os.fspath(masses)
    if hasattr(masses, "masses"):  # a Run, or anything holding a sample
        stated = getattr(masses, "total_mass", None)
        return masses.masses, stated if total_mass is None else total_mass, "sample"
    return masses, total_mass, "masses"


def fit(
    masses: Any,
    *,
    discrete: Optional[bool] = None,
    total_mass: Optional[float] = None,
    xmin: Optional[float] = None,
    xmax: Optional[float] = None,
    min_tail: int = 10,
    exhaustive_scan: bool = False,
    bins_per_decade: float = 5.0,
    ls_range: Optional[tuple] = None,
    bootstrap: int = 200,
    gof: int = 200,
    confidence: float = 0.95,
    seed: int = 1,
    threads: int = 0,
    significance: float = 0.1,
    group: str = "/fragments",
    column: str = "mass",
) -> FitResult:
    """Fits tau to a fragment-mass sample by every estimator, as ``shellfrag fit --json``.

    masses: a 1-D array of masses (each finite and > 0), a Run or other object with
    ``masses`` (and ``total_mass``), or the path of a sample file (HDF5, CSV, text; ``group``
    and ``column`` as the command's --group and --column).
    discrete: None decides by the data (discrete when every mass is a whole number).
    total_mass: the body's mass for the moments (default: the file's, else the sum).
    xmin: fix xmin instead of scanning it by the KS distance. xmax: the bounded fit's upper
    bound. ls_range: (lo, hi) bin centres of the least-squares line (None for either end:
    xmin, infinity). bootstrap, gof: replicates (0: none). seed fixes every random draw;
    threads (0: all cores) does not change the result.
    """
    values, total, where = _masses_of(masses, total_mass, group, column)
    lo, hi = ls_range if ls_range is not None else (None, None)
    nan = float("nan")
    kind = None if discrete is None else ("discrete" if discrete else "continuous")
    d = _core.fit_every_estimator(
        np.ascontiguousarray(values, dtype=np.float64),
        total,
        kind,
        nan if xmin is None else float(xmin),
        nan if xmax is None else float(xmax),
        int(min_tail),
        bool(exhaustive_scan),
        float(bins_per_decade),
        nan if lo is None else float(lo),
        nan if hi is None else float(hi),
        int(bootstrap),
        int(gof),
        float(confidence),
        int(seed),
        int(threads),
        float(significance),
        where,
    )
    rows = [FitRow(**{k: _nan_to_none(v) for k, v in r.items()}) for r in d["rows"]]
    mle = rows[0]
    return FitResult(
        kind=d["kind"],
        n=mle.n,
        tau=mle.tau,
        tau_err=mle.tau_err,
        xmin=mle.xmin,
        tau_low=mle.tau_low,
        tau_high=mle.tau_high,
        p_value=mle.p_value,
        rows=rows,
        vuong=[{k: _nan_to_none(v) for k, v in test.items()} for test in d["vuong"]],
        vuong_error=d["vuong_error"],
        moments=d["moments"],
        log_bins=d["log_bins"],
        bootstrap=d["bootstrap"],
        gof=d["gof"],
        xmin_scan=d["xmin_scan"],
        seed=int(seed),
    )


def log_bins(masses: Any, *, bins_per_decade: float = 5.0, lower: float = 0.0, discrete: bool = False) -> dict:
    """F(m) on logarithmic bins: count / (n width) per non-empty bin, with its Poisson error.

    lower: the lowest edge (0: the smallest mass, minus 1/2 for discrete data); discrete puts
    the edges at half-integers. Returns numpy arrays lower, upper, centre, count, F, error.
    """
    return _core.log_bins(np.ascontiguousarray(masses, dtype=np.float64), float(bins_per_decade), float(lower),
                          bool(discrete))


@dataclasses.dataclass
class ScanResult:
    """One scanned image's fragments (``shellfrag scan`` for one image).

    fragments: the fragment table, the columns of the command's CSV (label, area_px,
    area_mm2 [NaN without a resolution], cx, cy, bbox_x, bbox_y, bbox_w, bbox_h, perimeter_px,
    eq_diameter_px, touches_border) as numpy arrays, one entry per fragment of the sample.
    labels: the label image (height x width, 0 background, else the label), when asked for.
    total_px: every object pixel, dust included: the image's total mass.
    """

    fragments: dict
    width: int
    height: int
    bit_depth: int
    dpi: Optional[tuple]
    threshold_method: str
    threshold: Optional[float]
    foreground_px: int
    hole_px: int
    total_px: int
    dust_count: int
    dust_px: int
    border_count: int
    border_px: int
    objects_split: int
    comment: str
    labels: Optional[np.ndarray]

    @property
    def masses(self) -> np.ndarray:
        """The fragment masses in px (area_px as float), ready for fit()."""
        return self.fragments["area_px"].astype(np.float64)

    @property
    def total_mass(self) -> float:
        return float(self.total_px)

    def table(self):
        """The fragment table as a pandas DataFrame (needs pandas)."""
        import pandas  # optional: only this method needs it

        return pandas.DataFrame(self.fragments)


def scan(image: Any, *, labels: bool = False, **settings: Any) -> ScanResult:
    """Scans one image into its fragment table, as ``shellfrag scan``.

    image: a file path (PNG, TIFF, JPEG, BMP) or a 2-D numpy array of grey values (uint8 or
    uint16). settings: the keys of a scan settings file, e.g. dust=20, dpi=600,
    threshold={"method": "fixed", "value": 128}, labelling={"exclude_border": True}.
    labels=True also returns the label image.
    """
    name = "image" if isinstance(image, np.ndarray) else os.fspath(image)
    d = _core.scan_image(image if isinstance(image, np.ndarray) else name, _assignments(settings), labels, name)
    return ScanResult(**d)


@dataclasses.dataclass
class Run:
    """One simulation (``shellfrag simulate``): fragments, observables, final state.

    masses: fragment masses [kg], decreasing; node_fragment: per node (0 = heaviest);
    observables: the run file's /observables (numpy arrays by name, with step and time);
    initial_positions, final_positions: (N, 3) [m]; breaks: step, time, spring, strain of
    every break; scene: the resolved scene (TOML: every key with the value used);
    gas_escaped_time: when the gas left the opened shell [s] (NaN: never), only for
    load.venting = "open_shell" (None otherwise).
    """

    masses: np.ndarray
    node_count: np.ndarray
    node_fragment: np.ndarray
    total_mass: float
    node_mass: np.ndarray
    initial_positions: np.ndarray
    final_positions: np.ndarray
    triangles: np.ndarray
    springs: np.ndarray
    intact: np.ndarray
    stiffness: np.ndarray
    breaks: dict
    observables: dict
    status: str
    failure: str
    stop_reason: str
    steps: int
    end_time: float
    dt: float
    stable_dt: float
    wall_seconds: float
    stepping_seconds: float
    initial_velocity: float
    affine_elastic_constant_C: float
    breathing_omega: float
    damping_gamma: float
    damping_ratio: float
    damping_rate: float
    scene: str
    seed: int
    gas_escaped_time: Optional[float] = None


def simulate(
    scene: Union[PathLike, str, Mapping[str, Any]],
    *,
    threads: int = 1,
    output: Optional[PathLike] = None,
    keep_failed: bool = False,
    **settings: Any,
) -> Run:
    """Runs one scene, as ``shellfrag simulate`` (same scene and seed: the same bits).

    scene: a scene file (TOML path), TOML text (a str with a newline), or a dict of its keys.
    settings override scene keys as the command's --set does, e.g. seed=3,
    load={"energy": 800.0}, or **{"mesh.nodes": 500}. threads: OpenMP threads (results do not
    depend on it). output: also write the run file there (.h5, with its .xdmf sidecar).
    keep_failed: return a run that failed its checks (status says why) instead of raising
    NumericalError.
    """
    scene_file, scene_text = "", None
    if isinstance(scene, Mapping):
        scene_text = "\n".join(_toml_line(a) for a in _assignments(scene)) + "\n"
    elif isinstance(scene, str) and "\n" in scene:
        scene_text = scene
    else:
        scene_file = os.fspath(scene)
    command = f"python: shellfrag.simulate({scene_file or '<scene>'!r}, {settings!r})"
    d = _core.simulate_scene(
        scene_file,
        scene_text,
        _assignments(settings),
        int(threads),
        "" if output is None else os.fspath(output),
        bool(keep_failed),
        command,
    )
    return Run(**d)


@dataclasses.dataclass(frozen=True)
class Match:
    """The matched load (``shellfrag match``): value with its interval [low, high] in unit
    ("J" for an energy, "Pa" for a pressure), whether each end is bounded (False: the data do
    not identify the load beyond it), the objective followed, and every evaluation (load,
    round, runs, and all four objectives with misfit, error, model and experiment values).
    record: the match.json written."""

    parameter: str
    unit: str
    value: float
    low: float
    high: float
    low_bounded: bool
    high_bounded: bool
    best_evaluated: float
    objective: str
    cut: float
    experiment_shells: int
    runs: int
    runs_now: int
    wall_seconds: float
    record: str
    evaluations: list

    @property
    def identifiable(self) -> bool:
        return self.low_bounded and self.high_bounded


def match(
    experiment: PathLike,
    scene: PathLike,
    output: PathLike,
    *,
    load_range: Optional[Sequence[float]] = None,
    points: int = 9,
    refine: int = 2,
    seeds: int = 4,
    first_seed: int = 1,
    objective: str = "fragment_count",
    sigmas: float = 2.0,
    jobs: int = 0,
    **settings: Any,
) -> Match:
    """Finds the load of `scene` (E0 of an impact scene, P0 of a pressure scene) at which its
    broken shells match `experiment` (a ``shellfrag scan`` file or any mass sample), as
    ``shellfrag match``: runs go to output/runs (resumed: none is run twice), the record to
    output/match.json. load_range: (low, high) of the search (default: the scene's load / 10 to x 10);
    settings override scene keys as in simulate(); jobs: runs at once (0: one per core).
    """
    low, high = (0.0, 0.0) if load_range is None else (float(load_range[0]), float(load_range[1]))
    if load_range is not None and not (0 < low < high and math.isfinite(high)):
        raise UsageError(f"load_range ({low:g}, {high:g}): needs 0 < low < high (finite)")
    command = f"python: shellfrag.match({os.fspath(experiment)!r}, {os.fspath(scene)!r}, {os.fspath(output)!r})"
    d = _core.match_load(
        os.fspath(experiment),
        os.fspath(scene),
        os.fspath(output),
        _assignments(settings),
        low,
        high,
        int(points),
        int(refine),
        int(seeds),
        int(first_seed),
        str(objective),
        float(sigmas),
        int(jobs),
        command,
    )
    return Match(**d)


def _toml_line(assignment: str) -> str:
    """ "a.b=1" -> 'a.b = 1': a dotted-key line of a TOML document."""
    key, _, value = assignment.partition("=")
    return f"{key} = {value}"


def read_sample(path: PathLike, *, group: str = "/fragments", column: str = "mass") -> dict:
    """A mass sample file (HDF5, CSV, text) as the commands read it.

    Returns masses (numpy), unit, total_mass (the sum when the file states none),
    resolution_limit, provenance, format and written_by.
    """
    return _core.read_sample(os.fspath(path), group, column)


def read_run(path: PathLike) -> dict:
    """A run file of ``shellfrag simulate``: the fragment sample (masses [kg], total_mass,
    resolution_limit), load_kind and load, seed, scene, initial_positions and final_positions
    (N, 3), node_fragment, break_time and the observables (each with time and value)."""
    return _core.read_run(os.fspath(path))


def read_experiment(path: PathLike) -> dict:
    """An experiment file of ``shellfrag scan`` (or any mass sample): the pooled sample in px,
    per image its name, file, fragments, dust_count, dpi, masses and total_px, and what the lab
    stated (``experiment``: loading, drop_height_m, hole_diameter_mm, egg_mass_g, egg_length_mm,
    egg_width_mm, eggs; None where not stated)."""
    return _core.read_experiment(os.fspath(path))
