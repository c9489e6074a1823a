"""model.toml (flexjac.effects.model_file): escaped on writing, strict on reading (issue 9).

Promises checked: every string is written as an escaped TOML string, so no path or name
adds a line, a key or an effect; read_model_toml returns exactly what write_model_toml was
given and refuses anything diagnose does not write (unknown key, unknown or repeated
effect, a value where none belongs or out of its bounds, a non-finite or oversized number,
TOML nested too deep) with a ModelFileError naming the file and the key; derive/effects/models.py
reads the same file to the same model.
"""

from __future__ import annotations

import math
import tomllib

import pytest

from derive.effects.models import load_toml
from flexjac.diagnose.candidates import CANDIDATES, WRENCH_EFFECTS
from flexjac.effects.model_file import (
    EFFECT_VALUES,
    ModelFileError,
    ModelToml,
    read_model_toml,
    toml_string,
    write_model_toml,
)

GOOD = 'name = "s"\nlength_m = 0.355\nei_n_m2 = 1.15\nsource = "d.csv"\n'
NASTY = ['a"b', "back\\slash", "new\nline", "cr\rlf", "nul\x00", "del\x7f", "tab\t",
         '\n[[effects]]\nname = "large_deflection"', "é ü 中", "]] [[effects]]", "\udcff"]


@pytest.mark.parametrize("text", NASTY)
def test_toml_string_round_trips_through_tomllib(text):
    """Any text becomes one TOML string that tomllib reads back as that text (a lone
    surrogate, not valid Unicode in TOML, as the text \\xNN)."""
    parsed = tomllib.loads(f"x = {toml_string(text)}")
    assert list(parsed) == ["x"]
    assert parsed["x"] == (text if text != "\udcff" else "\\xFF")


def test_written_file_reads_back_exactly(tmp_path):
    """read_model_toml gives back what was written; derive's loader reads the same model."""
    effects = {"distributed_load": -2.5, "wrist_clamp": None, "stiffness_scale": math.exp(3.0),
               "port_compliance": 1234.5, "tip_angle_bias": -math.pi, "large_deflection": None}
    source = "/data/" + "".join(NASTY[:-1])
    path = write_model_toml(tmp_path / "model.toml", "My Session!", 0.355, 1.15, effects, source)
    assert read_model_toml(path) == ModelToml("my_session", 0.355, 1.15, effects, source)
    spec = load_toml(path)
    assert (spec.name, spec.length_m, spec.ei_n_m2, spec.effects) == ("my_session", 0.355, 1.15,
                                                                      effects)


def test_existing_model_file_is_not_replaced_without_overwrite(tmp_path):
    """write_model_toml refuses an existing file unless overwrite=True."""
    path = tmp_path / "model.toml"
    path.write_text("# mine\n")
    with pytest.raises(FileExistsError, match="model.toml"):
        write_model_toml(path, "s", 0.355, 1.15, {}, "d.csv")
    write_model_toml(path, "s", 0.355, 1.15, {}, "d.csv", overwrite=True)
    assert read_model_toml(path).effects == {}


def test_effect_names_are_those_diagnose_names():
    """The reader knows exactly the effects diagnose may name: the search's and the wrench
    section's."""
    assert tuple(EFFECT_VALUES) == tuple(CANDIDATES + WRENCH_EFFECTS)


@pytest.mark.parametrize("text, match", [
    (GOOD + "extra = 1\n", r"key 'extra': unknown key"),
    (GOOD + '[[effects]]\nname = "tip_lag"\n', r"key 'effects\[0\]\.name' must be one of"),
    (GOOD + '[[effects]]\nname = "tip_sensor_offset"\nvalue = 0.2\n',
     r"key 'effects\[0\]\.value' must be below L/2 = 0\.1775 m"),
    (GOOD + '[[effects]]\nname = "wrist_angle_scale"\nvalue = 0.5\n',
     r"key 'effects\[0\]\.value' must lie in \(-0\.5, 0\.5\)"),
    (GOOD + '[[effects]]\nname = "stream_lag"\n', r"key 'effects\[0\]\.value': missing"),
    (GOOD + '[[effects]]\nname = "wrist_clamp"\nvalue = 1.0\n',
     r"key 'effects\[0\]\.value': wrist_clamp takes no value"),
    (GOOD + '[[effects]]\nname = "wrist_clamp"\n[[effects]]\nname = "wrist_clamp"\n',
     r"key 'effects\[1\]\.name': wrist_clamp named twice"),
    (GOOD + '[[effects]]\nname = "stiffness_scale"\nvalue = 100.0\n',
     r"key 'effects\[0\]\.value' must lie in \[0\.0497871, 20\.0855\]"),
    (GOOD + '[[effects]]\nname = "port_compliance"\nvalue = inf\n',
     r"key 'effects\[0\]\.value' must be a finite number"),
    (GOOD + '[[effects]]\nname = "distributed_load"\nvalue = nan\n',
     r"key 'effects\[0\]\.value' must be a finite number"),
    (GOOD + '[[effects]]\nname = "distributed_load"\n', r"key 'effects\[0\]\.value': missing"),
    (GOOD + '[[effects]]\nname = "distributed_load"\nvalue = true\n',
     r"key 'effects\[0\]\.value' must be a number"),
    (GOOD + '[[effects]]\nname = "distributed_load"\nvalue = 3.0\nunit = "N/m"\n',
     r"key 'effects\[0\]\.unit': unknown key"),
    (GOOD.replace("0.355", "1" + "0" * 400), r"key 'length_m' must be a finite number, got an "
                                              r"integer of 401 digits"),
    (GOOD.replace("0.355", "-0.355"), r"key 'length_m' must lie in \(0, inf\)"),
    (GOOD.replace('"s"', '"a b"'), r"key 'name' must be 1 to 64 characters"),
    (GOOD.replace("ei_n_m2 = 1.15\n", ""), r"key 'ei_n_m2': missing"),
    (GOOD + "deep = " + "[" * 50000 + "]" * 50000 + "\n", r"(nested too deeply|unknown key)"),
    ('name = "s"\nname = "t"\n', r"not valid TOML"),
])
def test_anything_diagnose_does_not_write_is_refused_naming_the_key(tmp_path, text, match):
    """A ModelFileError naming the file and the key, never a traceback or a silent accept."""
    path = tmp_path / "model.toml"
    path.write_text(text)
    with pytest.raises(ModelFileError, match=rf"model\.toml: .*{match}"):
        read_model_toml(path)


def test_missing_or_binary_model_file_is_a_model_file_error(tmp_path):
    """A missing file, a folder or non-UTF-8 bytes: ModelFileError naming the path."""
    with pytest.raises(ModelFileError, match=r"nothere\.toml: no such model file"):
        read_model_toml(tmp_path / "nothere.toml")
    with pytest.raises(ModelFileError, match=r"is a folder"):
        read_model_toml(tmp_path)
    (tmp_path / "b.toml").write_bytes(b"name = \"\xff\"\n")
    with pytest.raises(ModelFileError, match=r"b\.toml: not UTF-8"):
        read_model_toml(tmp_path / "b.toml")


def test_writer_refuses_non_finite_values(tmp_path):
    """A non-finite fitted value is never written (load_model would refuse the file)."""
    with pytest.raises(ValueError, match="port_compliance must be a finite number"):
        write_model_toml(tmp_path / "m.toml", "s", 0.355, 1.15, {"port_compliance": math.inf}, "")
    assert not (tmp_path / "m.toml").exists()
