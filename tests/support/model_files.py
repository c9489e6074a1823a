"""A model.toml of the paper's shaft with the given effects, for the tests of generated effect
models (tests/effects/test_model.py, tests/casadi/test_function.py)."""

from __future__ import annotations

from pathlib import Path

L, EI = 0.355, 1.15


def write_model(folder: Path, effects_: dict) -> Path:
    """folder/model.toml naming ``effects_`` (name: value, None for a parameterless effect)."""
    lines = ['name = "t"', f"length_m = {L}", f"ei_n_m2 = {EI}"]
    for name, value in effects_.items():
        lines += ["[[effects]]", f'name = "{name}"'] + ([f"value = {value}"] if value is not None else [])
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "model.toml"
    path.write_text("\n".join(lines) + "\n")
    return path
