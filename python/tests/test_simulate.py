"""shellfrag.simulate against the command's run file on impact-small (the same bits), settings
as keywords, the run file readers, errors, and runs in threads (the GIL is released)."""

import threading

import numpy as np
import pytest

import shellfrag


def test_simulate_gives_the_commands_run_file_bit_for_bit(cli, source_dir, tmp_path):
    scene = source_dir / "data" / "scenes" / "impact-small.toml"
    cli("simulate", scene, "-o", tmp_path / "cli.h5")
    run = shellfrag.simulate(scene, output=tmp_path / "python.h5")
    theirs = shellfrag.read_run(tmp_path / "cli.h5")
    assert run.status == "completed" and run.steps > 0
    assert np.array_equal(run.masses, theirs["masses"]) and len(run.masses) > 1
    assert run.total_mass == theirs["total_mass"]
    assert np.array_equal(run.final_positions, theirs["final_positions"])
    assert np.array_equal(run.initial_positions, theirs["initial_positions"])
    assert np.array_equal(run.node_fragment, theirs["node_fragment"])
    assert np.array_equal(run.breaks["time"], theirs["break_time"])
    for name in ["kinetic_energy", "elastic_energy", "dissipated_energy", "intact_springs"]:
        assert np.array_equal(run.observables[name], theirs["observables"][name]["value"]), name
    assert run.scene == theirs["scene"] and run.seed == theirs["seed"] == 2005
    ours = shellfrag.read_run(tmp_path / "python.h5")  # the run file Python wrote
    assert np.array_equal(ours["final_positions"], theirs["final_positions"])
    assert ours["file"]["command"].startswith("python: shellfrag.simulate(")
    assert (tmp_path / "python.xdmf").exists()
    fitted = shellfrag.fit(run, bootstrap=0, gof=0)
    assert fitted.moments["total_mass"] == run.total_mass


def small_scene(**changes):
    scene = {"seed": 4, "mesh": {"nodes": 200}, "load": {"kind": "impact", "energy": 50.0},
             "time": {"max_time": 0.002}}
    scene.update(changes)
    return scene


def test_settings_are_scene_keys_as_keywords_or_dotted_names():
    a = shellfrag.simulate(small_scene(), seed=9, load={"energy": 80.0})
    b = shellfrag.simulate(small_scene(), **{"seed": 9, "load.energy": 80.0})
    assert np.array_equal(a.final_positions, b.final_positions)
    assert "energy = 80" in a.scene and a.seed == 9 and len(a.node_mass) == 200
    toml = "seed = 9\n[mesh]\nnodes = 200\n[load]\nkind = \"impact\"\nenergy = 80.0\n[time]\nmax_time = 0.002\n"
    assert np.array_equal(shellfrag.simulate(toml).final_positions, a.final_positions)


def test_an_open_shell_run_says_when_the_gas_left():
    pressure = {"kind": "pressure", "pressure": 6000.0, "venting": "open_shell"}
    run = shellfrag.simulate(small_scene(load=pressure, mesh={"nodes": 500}), damping={"kind": "node", "ratio": 0.3})
    assert len(run.masses) > 1 and 0.0 < run.gas_escaped_time <= run.end_time
    assert run.gas_escaped_time >= run.breaks["time"][0]
    assert shellfrag.simulate(small_scene()).gas_escaped_time is None  # only where the scene vents so


def test_runs_in_threads_give_the_serial_results():
    serial = [shellfrag.simulate(small_scene(), seed=s).final_positions for s in (1, 2)]
    results = {}

    def run(seed):
        results[seed] = shellfrag.simulate(small_scene(), seed=seed).final_positions

    threads = [threading.Thread(target=run, args=(s,)) for s in (1, 2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert np.array_equal(results[1], serial[0]) and np.array_equal(results[2], serial[1])


@pytest.mark.parametrize(
    "settings, error, message",
    [
        ({"mesh.nodes": 200, "no_such.key": 1}, shellfrag.InputError, "no_such.key"),
        ({"load.energy": float("inf")}, shellfrag.InputError, "load.energy"),
        ({"time.dt": 1.0}, shellfrag.NumericalError, "dt"),
        ({"threads": 0}, shellfrag.UsageError, "threads 0: must be in [1, 1024]"),
    ],
)
def test_bad_scenes_raise_with_the_commands_one_line_message(settings, error, message):
    threads = settings.pop("threads", 1)
    with pytest.raises(error) as caught:
        shellfrag.simulate(small_scene(), threads=threads, **settings)
    assert message in str(caught.value) and "\n" not in str(caught.value)


def test_an_output_that_is_not_a_run_file_is_refused_before_the_run(tmp_path):
    with pytest.raises(shellfrag.UsageError, match="output .*: a run file is HDF5 \\(with an .xdmf sidecar\\); use the extension .h5 or .hdf5"):
        shellfrag.simulate(small_scene(), output=tmp_path / "run.txt")
    assert not list(tmp_path.iterdir())


def test_read_experiment_gives_each_images_sample(cli, source_dir, tmp_path):
    cli("scan", source_dir / "data" / "scans" / "egg-2.png", "--dust", 20, "-o", tmp_path / "e.h5",
        "--drop-height", 0.25, "--egg-mass", 6.5, "--eggs", 1)
    experiment = shellfrag.read_experiment(tmp_path / "e.h5")
    assert experiment["experiment"] == {"loading": "impact", "drop_height_m": 0.25, "hole_diameter_mm": None,
                                        "egg_mass_g": 6.5, "egg_length_mm": None, "egg_width_mm": None, "eggs": 1}
    assert experiment["unit"] == "px" and len(experiment["images"]) == 1
    image = experiment["images"][0]
    assert np.array_equal(np.sort(image["masses"]), np.sort(experiment["masses"]))
    assert experiment["synthetic"] and image["total_px"] == experiment["total_mass"]
    sample = shellfrag.read_sample(tmp_path / "e.h5")
    assert sample["format"] == "hdf5" and np.array_equal(sample["masses"], experiment["masses"])
