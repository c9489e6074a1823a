"""The files of a simulated session, planar or 3-D: NAME.csv and NAME.json (the dataset
contract, docs/dataset-format.md) and NAME.answers.json (the hidden truth).  Imports only the
standard library, numpy and flexjac_truth.
"""

from __future__ import annotations

import contextlib
import csv
import json
import os
import tempfile
from pathlib import Path
from typing import IO, Protocol

import numpy as np

from .catalogue import EFFECTS
from .config import SessionConfig, SimulationError


class RecordedSession(Protocol):
    """What is written of a session (:class:`~flexjac_truth.sessions.Session` or
    :class:`~flexjac_truth.sessions3d.Session3D`): (N,) arrays by column name."""

    config: SessionConfig
    recorded: dict[str, np.ndarray]
    split: np.ndarray | None
    truth: dict[str, np.ndarray]


def write_dataset(session: RecordedSession, out_dir: Path, name: str, overwrite: bool, *,
                  numeric: list[str], description: str, fields: dict,
                  dimension: int | None = None) -> tuple[Path, Path, Path]:
    """Write NAME.csv (sample, the ``numeric`` columns, split), NAME.json (the sidecar: L, EI,
    the sensor noise and ``description``) and NAME.answers.json (the answers: the shared
    fields, then ``fields``, then the noise); returns the three paths."""
    check_writable(out_dir, name, overwrite)
    csv_path, json_path, answers_path = output_paths(out_dir, name)
    mode = "w" if overwrite else "x"
    cfg = session.config
    write_csv(csv_path, session, numeric, overwrite)
    sidecar = {"length_m": cfg.length_m, "ei_n_m2": cfg.ei_n_m2, "noise": sensor_noise(cfg),
               "description": description}
    write_json(json_path, sidecar, mode)
    answers = {**common_answers(cfg), **fields, "noise": sidecar["noise"]}
    write_answers(answers_path, mode, csv_path.name, cfg, answers, session.truth, dimension)
    return csv_path, json_path, answers_path


def output_paths(out_dir: Path, name: str) -> tuple[Path, Path, Path]:
    """(NAME.csv, NAME.json, NAME.answers.json) inside ``out_dir``."""
    out_dir = Path(out_dir)
    return (out_dir / f"{name}.csv", out_dir / f"{name}.json",
            out_dir / f"{name}.answers.json")


def write_csv(csv_path: Path, session: RecordedSession, numeric: list[str], overwrite: bool) -> None:
    """The session's rows: sample, the ``numeric`` columns of session.recorded at full precision
    (repr), then split if there is one (never over an existing file unless ``overwrite``)."""
    csv_path.parent.mkdir(parents=True, exist_ok=True)
    columns = ["sample", *numeric] + (["split"] if session.split is not None else [])
    with replacing(csv_path, overwrite, newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(columns)
        for i in range(session.config.n_samples):
            row = [str(i)] + [repr(float(session.recorded[c][i])) for c in numeric]
            if session.split is not None:
                row.append(session.split[i])
            writer.writerow(row)


@contextlib.contextmanager
def replacing(path: Path, overwrite: bool, **open_kwargs):
    """A text file (UTF-8) whose content becomes ``path`` when the block ends: written beside
    it under a temporary name and renamed over it, so that a symbolic link planted at ``path``
    is replaced, never followed (``--overwrite`` must not write into the file it points at).
    Without ``overwrite`` anything at ``path`` (a dangling link too) raises FileExistsError.
    (flexjac._runtime.outputs.replacing does the same for flexjac; this package imports no
    flexjac.)"""
    path = Path(path)
    if not overwrite and os.path.lexists(path):
        raise FileExistsError(17, "File exists", str(path))
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        handle: IO
        with open(fd, "w", encoding="utf-8", **open_kwargs) as handle:
            yield handle
        os.chmod(tmp, 0o644)
        if overwrite:
            os.replace(tmp, path)
        else:
            os.link(tmp, path)  # fails if anything appeared at path meanwhile
            os.unlink(tmp)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def check_writable(out_dir: Path, name: str, overwrite: bool = False) -> None:
    """Raise SimulationError if the outputs cannot or must not be written."""
    out_dir = Path(out_dir)
    if not name or any(ch in name for ch in "/\\") or name in (".", ".."):
        raise SimulationError(f"--name must be a plain file name, got {name!r}")
    if out_dir.exists() and not out_dir.is_dir():
        raise SimulationError(f"--out {out_dir} exists and is not a directory")
    existing = [str(p) for p in output_paths(out_dir, name) if p.exists()]
    if existing and not overwrite:
        raise SimulationError(f"refusing to overwrite existing {', '.join(existing)}")


def sensor_noise(cfg: SessionConfig) -> dict:
    """The sidecar's noise block (planar and 3-D sessions): the poses' standard deviations, and
    the wrist force/torque sensor's where the session has one."""
    noise = {"position_m": cfg.position_noise_m, "angle_rad": cfg.angle_noise_rad}
    if cfg.wrench:
        noise.update(force_n=cfg.force_noise_n, moment_n_m=cfg.moment_noise_n_m)
    return noise


def common_answers(cfg: SessionConfig) -> dict:
    """The answer-file fields planar and 3-D sessions share: the seed, the shaft and the
    parameters of the effects both simulate (0, 1 or None where the effect is absent)."""
    return {
        "seed": cfg.seed, "n_samples": cfg.n_samples, "length_m": cfg.length_m,
        "ei_nominal_n_m2": cfg.ei_n_m2,
        "stiffness_scale": cfg.effects.get("stiffness_scale") or 1.0,
        "distributed_load_n_per_m": cfg.effects.get("distributed_load") or 0.0,
        "port_stiffness_n_per_m": cfg.effects.get("port_compliance"),
        "tip_angle_bias_rad": cfg.effects.get("tip_angle_bias") or 0.0,
        "tip_sensor_offset_m": cfg.effects.get("tip_sensor_offset") or 0.0,
    }


def write_answers(answers_path: Path, mode: str, dataset: str, config: SessionConfig,
                  session_fields: dict, truth: dict[str, np.ndarray],
                  dimension: int | None = None) -> None:
    """NAME.answers.json (planar and 3-D sessions): the format, the dataset it answers, its
    ``dimension`` (3-D only), the simulated effects with their parameters, ``session_fields``
    (what the session was drawn from) and the ``truth`` columns; ``mode`` "x" or "w"."""
    answers: dict = {"format": "flexjac-simulation-answers/1", "dataset": dataset}
    if dimension is not None:
        answers["dimension"] = dimension
    answers["effects"] = [{"name": effect,
                           "parameter": None if EFFECTS[effect] is None else EFFECTS[effect][0],
                           "value": value} for effect, value in config.effects.items()]
    answers.update(session=session_fields, truth="@TRUTH@")
    # one compact line per truth column keeps the file small and still readable
    lines = ",\n".join(f"  {json.dumps(key)}: {json.dumps([float(v) for v in arr])}"
                        for key, arr in truth.items())
    text = json.dumps(answers, indent=1).replace('"@TRUTH@"', "{\n" + lines + "\n }")
    with replacing(answers_path, mode == "w") as handle:
        handle.write(text + "\n")


def write_json(path: Path, payload: dict, mode: str) -> None:
    """``payload`` as indented JSON and a newline; ``mode`` "x" or "w"."""
    with replacing(path, mode == "w") as handle:
        json.dump(payload, handle, indent=1)
        handle.write("\n")
