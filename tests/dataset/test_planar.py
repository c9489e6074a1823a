"""Specification of the dataset loader/writer (shared/spec/dataset.md).

Row numbers in error messages are line numbers of the CSV: header = row 1.
"""

from __future__ import annotations

import hashlib
import json
import math

import numpy as np
import pytest

from flexjac.dataset import REQUIRED_COLUMNS, DatasetError, load_dataset, write_dataset

HEADER = "sample,x_w,y_w,theta_w,x_t,y_t,theta_t,x_p,y_p,fx_t,fy_t,split"
ROWS = [
    "s0,0.0,0.0,0.01,0.35,0.01,0.03,0.2,0.002,0.1,1.0,train",
    "s1,0.01,-0.02,0.02,0.36,-0.01,0.04,0.2,0.002,-0.2,0.5,test",
    "s2,-0.01,0.01,-0.01,0.34,0.0,-0.03,0.2,0.002,0.3,-1.5,train",
]
SIDECAR = {"length_m": 0.355, "ei_n_m2": 1.15,
           "noise": {"position_m": 0.0003, "angle_rad": 0.002}, "description": "test"}


def write_files(tmp_path, header=HEADER, rows=ROWS, sidecar=SIDECAR, name="d"):
    """Write NAME.csv (header + rows, joined by newlines) and NAME.json; return the csv path."""
    csv_path = tmp_path / f"{name}.csv"
    csv_path.write_text("\n".join([header, *rows]) + "\n" if header is not None else "")
    if sidecar is not None:
        text = sidecar if isinstance(sidecar, str) else json.dumps(sidecar)
        (tmp_path / f"{name}.json").write_text(text)
    return csv_path


def replace_cell(row_index: int, column: str, value: str, rows=ROWS) -> list[str]:
    """``rows`` (default ROWS) with one cell replaced (row_index 0 is file row 2)."""
    names = HEADER.split(",")
    rows = [r.split(",") for r in rows]
    rows[row_index][names.index(column)] = value
    return [",".join(r) for r in rows]


def drop_column(column: str) -> tuple[str, list[str]]:
    names = HEADER.split(",")
    k = names.index(column)
    keep = lambda cells: ",".join(c for i, c in enumerate(cells) if i != k)  # noqa: E731
    return keep(names), [keep(r.split(",")) for r in ROWS]


# ------------------------------------------------------------------ valid files
def test_valid_file_loads_with_its_values_and_metadata(tmp_path):
    """A file following the contract loads: (N,) float arrays per required
    column, sample ids, split labels, length, EI, noise and description."""
    ds = load_dataset(write_files(tmp_path))
    assert len(ds) == ds.n_samples == 3
    for name in REQUIRED_COLUMNS:
        col = getattr(ds, name)
        assert col.shape == (3,) and col.dtype == float
    assert ds.x_t[1] == 0.36 and ds.fy_t[2] == -1.5
    assert list(ds.sample) == ["s0", "s1", "s2"]
    assert list(ds.split) == ["train", "test", "train"]
    assert (ds.length_m, ds.ei_n_m2) == (0.355, 1.15)
    assert ds.noise == {"position_m": 0.0003, "angle_rad": 0.002}
    assert ds.description == "test" and ds.path == tmp_path / "d.csv"


def test_unknown_columns_and_keys_are_ignored_and_optional_ones_may_be_absent(tmp_path):
    """Unknown columns and sidecar keys are ignored; sample, split, noise and
    description are optional (ids default to 0..N-1, split to None)."""
    header, rows = drop_column("split")
    header, rows = header.replace("sample", "comment"), rows
    csv_path = write_files(tmp_path, header + ",extra", [r + ",hello" for r in rows],
                           {"length_m": 0.3, "ei_n_m2": 2.0, "operator": "x"})
    ds = load_dataset(csv_path)
    assert ds.split is None and ds.noise is None and ds.description == ""
    assert list(ds.sample) == ["0", "1", "2"]


def test_command_line_overrides_replace_the_sidecar_values(tmp_path):
    """--length / --ei override the sidecar; with both, no sidecar is needed."""
    ds = load_dataset(write_files(tmp_path), length=0.4, ei=2.5)
    assert (ds.length_m, ds.ei_n_m2) == (0.4, 2.5)
    assert load_dataset(write_files(tmp_path), ei=3.0).length_m == 0.355
    bare = write_files(tmp_path, sidecar=None, name="bare")
    assert load_dataset(bare, length=0.3, ei=1.0).ei_n_m2 == 1.0


def test_angles_in_any_branch_are_unwrapped(tmp_path):
    """theta_w comes back within pi of the wrist-tip chord angle and theta_t
    within pi of theta_w, whatever 2 pi branch the file used."""
    rows = replace_cell(0, "theta_w", repr(0.01 + 6 * math.pi))
    rows = replace_cell(0, "theta_t", repr(0.03 - 4 * math.pi), rows)
    rows = replace_cell(2, "theta_w", repr(-0.01 - 2 * math.pi), rows)
    rows = replace_cell(2, "theta_t", repr(-0.03 + 2 * math.pi), rows)
    ds = load_dataset(write_files(tmp_path, rows=rows))
    assert ds.theta_w == pytest.approx([0.01, 0.02, -0.01], abs=1e-12)
    assert ds.theta_t == pytest.approx([0.03, 0.04, -0.03], abs=1e-12)
    # a shaft pointing along -x: angles near pi stay continuous across the cut
    flipped = write_files(tmp_path, rows=["0,0,0,3.13,-0.35,0.0,-3.13,-0.2,0,0,1,train"],
                          name="flipped")
    one = load_dataset(flipped)
    assert one.theta_w[0] == pytest.approx(3.13) and one.theta_t[0] == pytest.approx(
        2 * math.pi - 3.13)


def test_loading_never_modifies_the_input_files(tmp_path):
    """The CSV and sidecar bytes are identical before and after loading."""
    csv_path = write_files(tmp_path, rows=replace_cell(0, "theta_w", "7.0"))
    files = [csv_path, csv_path.with_suffix(".json")]
    before = [hashlib.sha256(f.read_bytes()).hexdigest() for f in files]
    load_dataset(csv_path, length=0.5)
    assert [hashlib.sha256(f.read_bytes()).hexdigest() for f in files] == before


def test_blank_lines_are_skipped_and_rows_are_line_numbers(tmp_path):
    """Blank lines are skipped; an error below them names the file line."""
    rows = [ROWS[0], "", ROWS[1], "oops," + ROWS[2][3:]]
    ds = load_dataset(write_files(tmp_path, rows=rows[:3]))
    assert ds.n_samples == 2  # the blank line is no sample, and the rows after it are read
    assert list(ds.x_w) == [0.0, 0.01] and list(ds.fy_t) == [1.0, 0.5]
    rows[3] = replace_cell(2, "y_t", "abc")[2]
    with pytest.raises(DatasetError, match=r"row 5, column 'y_t'"):
        load_dataset(write_files(tmp_path, rows=rows))


def test_split_indices_follow_the_column_or_a_reproducible_draw(tmp_path):
    """split_indices() returns the split column's rows, or without one a
    reproducible random ~30 % test split (seeded, disjoint, covering all)."""
    train, test = load_dataset(write_files(tmp_path)).split_indices()
    assert list(train) == [0, 2] and list(test) == [1]
    header, rows = drop_column("split")
    rows = [",".join([str(i)] + rows[i % 3].split(",")[1:]) for i in range(20)]
    ds = load_dataset(write_files(tmp_path, header, rows, name="nosplit"))
    train, test = ds.split_indices(seed=4)
    assert len(test) == 6 and len(train) == 14
    assert sorted([*train, *test]) == list(range(20))
    again = ds.split_indices(seed=4)
    assert np.array_equal(again[0], train) and np.array_equal(again[1], test)
    assert not np.array_equal(ds.split_indices(seed=5)[1], test)


def test_write_dataset_round_trips_and_refuses_to_overwrite(tmp_path):
    """write_dataset writes CSV + sidecar that load back exactly; an existing
    file is not replaced unless overwrite=True."""
    ds = load_dataset(write_files(tmp_path))
    out = tmp_path / "out" / "copy.csv"
    write_dataset(ds, out)
    back = load_dataset(out)
    for name in REQUIRED_COLUMNS:
        assert np.array_equal(getattr(back, name), getattr(ds, name))
    assert list(back.split) == list(ds.split) and back.noise == ds.noise
    with pytest.raises(DatasetError, match="refusing to overwrite"):
        write_dataset(ds, out)
    arrays = {name: getattr(ds, name) * 2 for name in REQUIRED_COLUMNS}
    write_dataset(arrays, out, length_m=0.5, ei_n_m2=1.0, overwrite=True)
    again = load_dataset(out)
    assert again.length_m == 0.5 and again.split is None and again.x_t[1] == 0.72


# ------------------------------------------------------------------ refused files
CELL_ERRORS = [
    ("theta_t", "", "empty cell"),
    ("x_w", "   ", "empty cell"),
    ("y_p", "nan", "nan"),
    ("fx_t", "NaN", "nan"),
    ("x_t", "inf", "not a finite number"),
    ("fy_t", "-Infinity", "not a finite number"),
    ("y_w", "1e999", "not a finite number"),
    ("theta_w", "abc", "not a number"),
    ("x_p", "0,2", None),  # a decimal comma shifts the cells
    ("split", "validation", "'train' or 'test'"),
]


@pytest.mark.parametrize(("column", "cell", "problem"), CELL_ERRORS)
def test_bad_cells_are_refused_naming_file_row_and_column(tmp_path, column, cell, problem):
    """Empty cells, nan, inf, text and bad split labels are refused with the
    file, the row (header = 1, so the 2nd sample is row 3) and the column."""
    csv_path = write_files(tmp_path, rows=replace_cell(1, column, cell))
    with pytest.raises(DatasetError, match="row 3") as info:
        load_dataset(csv_path)
    message = str(info.value)
    assert str(csv_path) in message and "row 3" in message
    if problem is not None:
        assert f"column '{column}'" in message and problem in message
    else:
        assert "column 13" in message  # the extra cell beyond the header


STRUCTURE_ERRORS = [
    ("missing column", lambda: drop_column("fy_t"), r"row 1 \(header\), column 'fy_t'"),
    ("duplicated column", lambda: (HEADER + ",x_w", [r + ",1" for r in ROWS]),
     r"row 1, column 'x_w': duplicated"),
    ("empty file", lambda: (None, []), "empty file"),
    ("header only", lambda: (HEADER, []), "no data rows"),
    ("short row", lambda: (HEADER, [ROWS[0], ROWS[1].rsplit(",", 2)[0]]),
     r"row 3, column 'fy_t': missing cell"),
    ("wrist = tip", lambda: (HEADER, [ROWS[0], "s1,0.1,0.2,0,0.1,0.2,0,0,0,0,0,test"]),
     r"row 3, columns 'x_w', 'y_w', 'x_t', 'y_t': wrist and tip coincide"),
]


@pytest.mark.parametrize(("case", "make", "pattern"), STRUCTURE_ERRORS,
                         ids=[c[0] for c in STRUCTURE_ERRORS])
def test_bad_structure_is_refused_naming_file_row_and_column(tmp_path, case, make, pattern):
    """A missing or duplicated required column, an empty file, a header
    without rows, a ragged row and coincident wrist/tip are refused."""
    header, rows = make()
    csv_path = write_files(tmp_path, header, rows)
    with pytest.raises(DatasetError, match=pattern) as info:
        load_dataset(csv_path)
    assert str(info.value).startswith(str(csv_path))


SIDECAR_ERRORS = [
    ({**SIDECAR, "length_m": -0.355}, "key 'length_m' must be a finite number > 0"),
    ({**SIDECAR, "length_m": 0}, "key 'length_m'"),
    ({**SIDECAR, "ei_n_m2": 0.0}, "key 'ei_n_m2' must be a finite number > 0"),
    ({**SIDECAR, "ei_n_m2": "1.15"}, "key 'ei_n_m2' must be a number"),
    ({"ei_n_m2": 1.15}, "missing required key 'length_m'"),
    ({**SIDECAR, "noise": {"position_m": -1}}, "key 'noise.position_m'"),
    ('{"length_m": 0.355, "ei_n_m2": 1.15,}', "malformed JSON at line 1"),
    ("[0.355, 1.15]", "must hold a JSON object"),
]


@pytest.mark.parametrize(("sidecar", "problem"), SIDECAR_ERRORS)
def test_bad_sidecars_are_refused_naming_the_sidecar_and_key(tmp_path, sidecar, problem):
    """Zero/negative/non-numeric length or stiffness, a missing key, bad noise
    and malformed JSON are refused with the sidecar's path and the key."""
    csv_path = write_files(tmp_path, sidecar=sidecar)
    with pytest.raises(DatasetError, match=problem) as info:
        load_dataset(csv_path)
    assert str(info.value).startswith(str(tmp_path / "d.json"))


def test_bad_overrides_and_a_missing_sidecar_are_refused(tmp_path):
    """Zero or negative --length / --ei are refused naming the option; a
    missing sidecar is an error unless both overrides are given."""
    csv_path = write_files(tmp_path)
    with pytest.raises(DatasetError, match=r"d.csv: --length must be a finite number > 0"):
        load_dataset(csv_path, length=-1.0)
    with pytest.raises(DatasetError, match=r"--ei must be a finite number > 0"):
        load_dataset(csv_path, ei=0.0)
    bare = write_files(tmp_path, sidecar=None, name="bare")
    with pytest.raises(DatasetError, match=r"bare.json: sidecar not found"):
        load_dataset(bare, length=0.3)
    with pytest.raises(DatasetError, match="no such dataset file"):
        load_dataset(tmp_path / "absent.csv")
    assert issubclass(DatasetError, ValueError)


def test_theta_t_is_unwrapped_about_theta_w_not_the_chord():
    """Module promise: theta_w lies within pi of the chord angle, and theta_t within pi of
    that theta_w (not of the chord): with the chord at 0 and both angles near +-3 rad the tip
    angle is moved next to the wrist's (3.0 -> 3.0, -3.0 -> 2 pi - 3.0), whatever the branch."""
    from flexjac.dataset import unwrap_angles

    for k in (-2, 0, 3):
        tw, tt = unwrap_angles(np.array([0.0]), np.array([0.0]), np.array([3.0 + 2 * math.pi * k]),
                               np.array([0.3]), np.array([0.0]), np.array([-3.0 - 2 * math.pi * k]))
        assert tw[0] == pytest.approx(3.0) and tt[0] == pytest.approx(2 * math.pi - 3.0)
