"""The dataset writer refuses what the contract (shared/spec/dataset.md) does not allow, naming
the file and what is wrong, and writes nothing; and the seeded split of a session too small to
hold out a row keeps every row for training.

These are the in-memory twins of the reader's refusals: a user building a Dataset from their own
arrays (a tracker log read by their code) meets them before any file exists.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexjac.dataset import REQUIRED_COLUMNS, DatasetError, load_dataset, write_dataset


def columns(n: int = 3) -> dict[str, np.ndarray]:
    """A mapping with every required column: n rows of a plausible straight configuration."""
    rng = np.random.default_rng(0)
    return {name: rng.normal(0.0, 0.01, n) + (0.35 if name == "x_t" else 0.0)
            for name in REQUIRED_COLUMNS}


def refused(tmp_path, data, match, **kw):
    out = tmp_path / "d.csv"
    with pytest.raises(DatasetError, match=match):
        write_dataset(data, out, **kw)
    assert not out.exists() and not out.with_suffix(".json").exists(), "a refused write wrote a file"


def test_a_mapping_without_a_required_column_is_refused_naming_it(tmp_path):
    data = columns()
    del data["theta_t"]
    refused(tmp_path, data, r"missing required column\(s\) theta_t", length_m=0.3, ei_n_m2=1.0)


@pytest.mark.parametrize("missing", ["length_m", "ei_n_m2"])
def test_a_mapping_needs_the_length_and_the_stiffness(tmp_path, missing):
    kw = {"length_m": 0.3, "ei_n_m2": 1.0}
    del kw[missing]
    refused(tmp_path, columns(), "length_m and ei_n_m2 are required", **kw)


@pytest.mark.parametrize("key, value", [("length_m", 0.0), ("ei_n_m2", -1.0), ("length_m", np.nan)])
def test_a_length_or_stiffness_that_is_not_positive_is_refused_naming_the_key(tmp_path, key, value):
    kw = {"length_m": 0.3, "ei_n_m2": 1.0, key: value}
    refused(tmp_path, columns(), f"key '{key}'", **kw)


def test_columns_of_unequal_length_are_refused_naming_the_column(tmp_path):
    data = columns()
    data["y_p"] = data["y_p"][:2]
    refused(tmp_path, data, r"column 'y_p' must have N >= 1 values like x_w \(3\), got 2",
            length_m=0.3, ei_n_m2=1.0)


def test_an_empty_session_is_refused(tmp_path):
    refused(tmp_path, columns(0), r"column 'x_w' must have N >= 1 values", length_m=0.3, ei_n_m2=1.0)


def test_a_non_finite_value_is_refused_with_the_row_it_would_have_in_the_file(tmp_path):
    data = columns()
    data["fx_t"][1] = np.inf
    # header = row 1, so the second sample is row 3 of the CSV the user would get
    refused(tmp_path, data, r"row 3, column 'fx_t': not a finite number", length_m=0.3, ei_n_m2=1.0)


@pytest.mark.parametrize("split", [["train", "test"], ["train", "test", "validation"]])
def test_a_split_that_is_not_one_train_or_test_label_per_row_is_refused(tmp_path, split):
    refused(tmp_path, columns(), "column 'split' must hold N 'train'/'test' labels",
            length_m=0.3, ei_n_m2=1.0, split=np.array(split))


def test_a_valid_mapping_is_written_and_reads_back_exactly(tmp_path):
    """The refusals above refuse only what is wrong: the same mapping, whole, round-trips
    (positions and forces bit for bit; the angles through the reader's unwrapping, which
    re-expresses them about the chord: equal to rounding)."""
    data = columns()
    out, _ = write_dataset(data, tmp_path / "d.csv", length_m=0.3, ei_n_m2=1.0,
                           split=np.array(["train", "test", "train"]))
    back = load_dataset(out)
    for name in REQUIRED_COLUMNS:
        if name.startswith("theta"):
            np.testing.assert_allclose(getattr(back, name), data[name], rtol=0, atol=1e-15)
        else:
            assert np.array_equal(getattr(back, name), data[name])
    assert list(back.split) == ["train", "test", "train"]


@pytest.mark.parametrize("fraction", [0.0, 0.3, 0.99])
def test_a_one_row_session_is_all_training_whatever_the_fraction(tmp_path, fraction):
    """A session of one row cannot hold one out: the seeded split keeps it for training (and
    holds out none), where a session of N >= 2 always holds out between 1 and N - 1 rows."""
    out, _ = write_dataset(columns(1), tmp_path / "one.csv", length_m=0.3, ei_n_m2=1.0)
    train, test = load_dataset(out).split_indices(seed=3, test_fraction=fraction)
    assert train.tolist() == [0] and test.tolist() == []
    out, _ = write_dataset(columns(2), tmp_path / "two.csv", length_m=0.3, ei_n_m2=1.0)
    train, test = load_dataset(out).split_indices(seed=3, test_fraction=fraction)
    assert len(test) == 1 and sorted(train.tolist() + test.tolist()) == [0, 1]
