"""shellfrag.scan against the command's CSV on a bundled scan, on arrays with a known answer,
and its checks of bad input."""

import csv

import numpy as np
import pytest

import shellfrag

COLUMNS = ["label", "area_px", "area_mm2", "cx", "cy", "bbox_x", "bbox_y", "bbox_w", "bbox_h", "perimeter_px",
           "eq_diameter_px", "touches_border"]


def test_scan_gives_the_commands_fragment_table(cli, source_dir, tmp_path):
    image = source_dir / "data" / "scans" / "egg-1.png"
    table = tmp_path / "fragments.csv"
    cli("scan", image, "--no-fill-holes", "--dust", 20, "--csv", table)
    with open(table, newline="") as f:
        rows = list(csv.DictReader(f))
    result = shellfrag.scan(image, labelling={"fill_holes": False}, dust=20)
    assert len(rows) == len(result.fragments["label"]) > 500  # 682 pieces above the dust cut-off
    for name in COLUMNS:
        ours = result.fragments[name]
        theirs = [float(r[name]) if r[name] != "" else float("nan") for r in rows]
        # shortest round-trip decimals in the CSV: equal text means the same double
        assert ours.astype(np.float64).tolist() == theirs, name
    assert result.dpi is not None and result.comment.startswith("synthetic")
    assert result.total_px >= result.fragments["area_px"].sum() + result.dust_px


def test_an_array_scans_to_its_known_pieces_and_labels():
    page = np.full((60, 80), 250, dtype=np.uint8)  # white page
    page[10:20, 10:30] = 20  # 10 x 20 = 200 px
    page[30:50, 40:45] = 20  # 20 x 5 = 100 px
    page[55, 70] = 20  # 1 px: dust below the cut-off
    result = shellfrag.scan(page, dust=5, labels=True)
    assert result.fragments["area_px"].tolist() == [200, 100]
    assert result.fragments["bbox_w"].tolist() == [20, 5]
    assert result.fragments["perimeter_px"].tolist() == [2 * (20 + 10), 2 * (5 + 20)]
    assert result.dust_count == 1 and result.dust_px == 1 and result.total_px == 301
    assert np.isnan(result.fragments["area_mm2"]).all()  # no resolution stated
    assert result.labels.shape == (60, 80) and result.labels.dtype == np.int32
    assert (result.labels == 1).sum() == 200 and (result.labels == 2).sum() == 100
    with_dpi = shellfrag.scan(page, dust=5, dpi=254)  # 0.1 mm pixels
    assert with_dpi.fragments["area_mm2"].tolist() == pytest.approx([2.0, 1.0])
    assert shellfrag.scan(page.astype(np.uint16) * 200, dust=5).fragments["area_px"].tolist() == [200, 100]


@pytest.mark.parametrize(
    "image, settings, error, message",
    [
        (np.zeros((4, 4, 3), dtype=np.uint8), {}, shellfrag.InputError, "image: expected a 2-D array"),
        (np.zeros((4, 4)), {}, shellfrag.InputError, "image: expected grey values of dtype uint8 or uint16"),
        (np.zeros((4, 4), dtype=np.uint8), {"no_such_key": 1}, shellfrag.InputError, "no_such_key"),
        (np.zeros((4, 4), dtype=np.uint8), {"dust": -3}, shellfrag.InputError, "dust"),
        ("no-such-image.png", {}, shellfrag.InputError, "no-such-image.png"),
    ],
)
def test_bad_input_raises_with_a_message_naming_it(image, settings, error, message):
    with pytest.raises(error) as caught:
        shellfrag.scan(image, **settings)
    assert message in str(caught.value) and "\n" not in str(caught.value)
