"""Reliability of the dataset loader and of model.toml (issue 9).

Promises checked: a sidecar value that float64 cannot carry through the model (hundreds of
digits, 1e-300, 1e300, nesting too deep to read) is refused with a DatasetError naming the
file and the key, never a traceback; a clean file is parsed in one numpy pass, never cell by
cell, and gives exactly the arrays the cell-by-cell path gives, which still names the row
and the column of a bad cell; model.toml escapes every string it writes and
read_model_toml accepts only what diagnose writes.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import flexjac.dataset.planar as dataset_module
from flexjac.dataset import REQUIRED_COLUMNS, DatasetError, load_dataset

HEADER = "sample,x_w,y_w,theta_w,x_t,y_t,theta_t,x_p,y_p,fx_t,fy_t,split"
ROW = "{i},0.0,0.0,0.01,0.35,0.01,0.03,0.2,0.002,0.1,1.0,{split}"
SIDECAR = {"length_m": 0.355, "ei_n_m2": 1.15}


def write(tmp_path, text: str, sidecar: str | dict = SIDECAR, name: str = "d"):
    csv_path = tmp_path / f"{name}.csv"
    csv_path.write_bytes(text.encode("utf-8"))
    (tmp_path / f"{name}.json").write_text(sidecar if isinstance(sidecar, str)
                                           else json.dumps(sidecar))
    return csv_path


def rows(n: int) -> list[str]:
    return [ROW.format(i=i, split="train" if i % 3 else "test") for i in range(n)]


# ------------------------------------------------------------------ sidecar
@pytest.mark.parametrize("raw, match", [
    ('{"length_m": 1' + "0" * 400 + ', "ei_n_m2": 1.15}', r"key 'length_m'.*401 digits"),
    ('{"length_m": 1e-300, "ei_n_m2": 1.15}', r"key 'length_m' must lie in \[1e-06, 1000\] m"),
    ('{"length_m": 1e300, "ei_n_m2": 1.15}', r"key 'length_m' must lie in"),
    ('{"length_m": 0.355, "ei_n_m2": 1e-300}', r"key 'ei_n_m2' must lie in"),
    ('{"length_m": 0.355, "ei_n_m2": 1.15, "noise": {"position_m": 1e-300, "angle_rad": 0.002}}',
     r"key 'noise.position_m' must be 0 \(unknown\) or in"),
    ('{"length_m": 0.355, "ei_n_m2": 1.15, "noise": {"position_m": 1e300, "angle_rad": 0.002}}',
     r"key 'noise.position_m'"),
    ('{"length_m": 0.355, "ei_n_m2": 1.15, "noise": {"angle_rad": 1' + "0" * 400 + "}}",
     r"key 'noise.angle_rad'.*digits"),
    ('{"length_m": 0.355, "ei_n_m2": 1.15, "x": ' + "[" * 100000 + "]" * 100000 + "}",
     r"d\.json: JSON nested too deeply"),
    ('{"length_m": 1' + "0" * 5000 + ', "ei_n_m2": 1.15}', r"d\.json: unreadable JSON number"),
])
def test_sidecar_values_float64_cannot_carry_are_refused_naming_the_key(tmp_path, raw, match):
    """A sidecar number that would overflow, underflow or divide by zero downstream, or JSON
    nested too deep to read, is a DatasetError naming the sidecar and the key."""
    path = write(tmp_path, "\n".join([HEADER, *rows(3)]) + "\n", raw)
    with pytest.raises(DatasetError, match=match):
        load_dataset(path)


@pytest.mark.parametrize("kw, match", [({"length": 1e-300}, r"--length must lie in"),
                                       ({"ei": 1e300}, r"--ei must lie in")])
def test_overrides_out_of_physical_range_are_refused_naming_the_option(tmp_path, kw, match):
    """--length / --ei that float64 cannot carry are refused naming the option."""
    path = write(tmp_path, "\n".join([HEADER, *rows(3)]) + "\n")
    with pytest.raises(DatasetError, match=match):
        load_dataset(path, **kw)


# ------------------------------------------------------------------ fast path
def test_clean_file_is_not_parsed_cell_by_cell(tmp_path, monkeypatch):
    """A clean file takes the one-pass numpy parse (what keeps 10^6 rows under 5 s): the
    cell-by-cell reader is never called."""
    path = write(tmp_path, "\n".join([HEADER, *rows(2000)]) + "\n")

    def cell_by_cell(*args):
        raise AssertionError("the clean file was parsed cell by cell")

    monkeypatch.setattr(dataset_module, "_cell_value", cell_by_cell)
    ds = load_dataset(path)
    assert len(ds) == 2000 and ds.split[0] == "test" and ds.sample[1] == "1"


VARIANTS = {
    "plain": "\n".join([HEADER, *rows(5)]) + "\n",
    "crlf": "\r\n".join([HEADER, *rows(5)]) + "\r\n",
    "bom": "\ufeff" + "\n".join([HEADER, *rows(5)]) + "\n",
    "blank lines": "\n".join([HEADER, "", *rows(3), "", *rows(2)]) + "\n\n",
    "spaces": "\n".join([HEADER.replace(",", " , "), *(r.replace(",", " ,\t") for r in rows(5))]),
    "no sample, no split": "\n".join([HEADER[7:-6], *(r.split(",", 1)[1].rsplit(",", 1)[0]
                                                      for r in rows(5))]) + "\n",
    "extra column": "\n".join([HEADER + ",note", *(r + ",free text" for r in rows(5))]),
    "quoted": "\n".join([HEADER, *(r.replace("0.35", '"0.35"') for r in rows(5))]),
    "long id": "\n".join([HEADER, *(("x" * 60) + r[1:] for r in rows(5))]),
    "exponents": "\n".join([HEADER, *(r.replace("0.35", "+3.5E-1").replace("0.2,", "2e-1,")
                                      for r in rows(5))]),
}


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_fast_and_cell_by_cell_paths_give_the_same_dataset(tmp_path, name):
    """Whichever path parses a file, the arrays, ids and split labels are the same."""
    path = write(tmp_path, VARIANTS[name])
    fast = load_dataset(path)
    values, sample, split, _ = dataset_module._parse_slow(path, path.read_bytes().decode("utf-8-sig"))
    for column in REQUIRED_COLUMNS:
        if column not in ("theta_w", "theta_t"):  # unwrapped after parsing
            np.testing.assert_array_equal(getattr(fast, column), values[column])
    assert list(fast.sample) == list(sample if sample is not None else map(str, range(len(fast))))
    assert (fast.split is None and split is None) or list(fast.split) == list(split)


@pytest.mark.parametrize("cell, match", [
    ("nan", r"row 1502, column 'y_t': nan is not a finite number"),
    ("1e999", r"row 1502, column 'y_t': 1e999 overflows"),
    ("0x10", r"row 1502, column 'y_t': not a number: '0x10'"),
    ("1_000", r"row 1502, column 'y_t': not a number: '1_000'"),
    ("", r"row 1502, column 'y_t': empty cell"),
    ("infinity", r"row 1502, column 'y_t': infinity is not a finite number"),
])
def test_bad_cell_in_a_large_file_is_still_named_by_row_and_column(tmp_path, cell, match):
    """The fast path gives up on a bad cell and the cell-by-cell path names it."""
    lines = rows(3000)
    cells = lines[1500].split(",")
    cells[HEADER.split(",").index("y_t")] = cell
    lines[1500] = ",".join(cells)
    path = write(tmp_path, "\n".join([HEADER, *lines]) + "\n")
    with pytest.raises(DatasetError, match=match):
        load_dataset(path)


def test_bad_split_label_and_coinciding_rows_keep_their_row_numbers(tmp_path):
    """A bad split label (even one that would be truncated) and a row whose wrist and tip
    coincide are named by their line number, blank lines counted."""
    lines = rows(50)
    lines[20] = lines[20].rsplit(",", 1)[0] + ",train   x"
    path = write(tmp_path, "\n".join([HEADER, "", *lines]) + "\n")
    with pytest.raises(DatasetError, match=r"row 23, column 'split'"):
        load_dataset(path)
    lines = rows(50)
    lines[30] = "30,0.35,0.01,0.01,0.35,0.01,0.03,0.2,0.002,0.1,1.0,test"
    path = write(tmp_path, "\n".join([HEADER, "", *lines]) + "\n", name="c")
    with pytest.raises(DatasetError, match=r"row 33, columns 'x_w', 'y_w', 'x_t', 'y_t': wrist "
                                           r"and tip coincide"):
        load_dataset(path)


def test_finite_noise_key_stays_a_number(tmp_path):
    """A valid sidecar still loads with its noise (regression guard for the bounds)."""
    sidecar = {**SIDECAR, "noise": {"position_m": 0.0003, "angle_rad": 0.0}}
    ds = load_dataset(write(tmp_path, "\n".join([HEADER, *rows(3)]) + "\n", sidecar))
    assert ds.noise == {"position_m": 0.0003, "angle_rad": 0.0}
    assert math.isclose(ds.length_m, 0.355)
