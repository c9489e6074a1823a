"""Wall time and peak memory of `flexjac diagnose` per dataset size, and of loading 10^6 rows.

    .venv/bin/python tools/measure/diagnose_cost.py [--sizes 1000 10000 100000]
        [--loader-rows 1000000] [--data DIR]

Datasets come from `flexjac simulate-dataset --effect none` (kept in DIR, default
/tmp/flexjac-cost, and reused); the loader's 10^6-row file repeats the largest one's rows
(the parse cost does not depend on the values).  Each measurement runs in its own process;
its peak resident memory is that process's ru_maxrss (os.wait4).  Prints one line per size
and the growth exponent of the time between consecutive sizes.
"""

from __future__ import annotations

import argparse
import math
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

FLEXJAC = [sys.executable, "-m", "flexjac.cli.command"]
LOAD = ("import sys, time; from flexjac.dataset import load_dataset; t = time.perf_counter(); "
        "ds = load_dataset(sys.argv[1]); print(len(ds), time.perf_counter() - t)")


def measured(argv: list[str]) -> tuple[float, float, str]:
    """(wall time s, peak RSS MB, stdout) of one child process (output through temporary
    files, so that the child can be reaped by os.wait4, which reports its own ru_maxrss)."""
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        t0 = time.perf_counter()
        proc = subprocess.Popen(argv, stdout=out, stderr=err, text=True)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - t0
        proc.returncode = os.waitstatus_to_exitcode(status)  # already reaped
        out.seek(0)
        err.seek(0)
        if proc.returncode != 0:
            raise SystemExit(f"{' '.join(argv)} failed:\n{err.read()}")
        return wall, usage.ru_maxrss / 1024, out.read()


def dataset(folder: Path, n: int) -> Path:
    out = folder / f"n{n}"
    csv_path = out / "session.csv"
    if not csv_path.exists():
        subprocess.run([*FLEXJAC, "simulate-dataset", "--effect", "none", "--samples", str(n),
                        "--seed", "1", "--out", str(out)], check=True, capture_output=True)
    return csv_path


def tiled(source: Path, rows: int) -> Path:
    target = source.parent.parent / f"tiled{rows}" / "session.csv"
    if not target.exists():
        target.parent.mkdir(parents=True, exist_ok=True)
        lines = source.read_text().splitlines(keepends=True)
        header, body = lines[0], lines[1:]
        with target.open("w") as fh:
            fh.write(header)
            for k in range(rows):
                fh.write(body[k % len(body)])
        target.with_suffix(".json").write_text(source.with_suffix(".json").read_text())
    return target


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000, 100000])
    parser.add_argument("--loader-rows", type=int, default=1_000_000)
    parser.add_argument("--data", type=Path, default=Path("/tmp/flexjac-cost"))
    args = parser.parse_args()
    previous = None
    for n in args.sizes:
        csv_path = dataset(args.data, n)
        out = args.data / f"n{n}-diagnosis"
        wall, peak, _ = measured([*FLEXJAC, "diagnose", str(csv_path), "--out", str(out),
                                  "--no-plots", "--force"])
        growth = ""
        if previous is not None:
            growth = f"  time ~ N^{math.log(wall / previous[1]) / math.log(n / previous[0]):.2f}"
        print(f"diagnose {n:>8} rows: {wall:7.1f} s  peak {peak:7.0f} MB{growth}", flush=True)
        previous = (n, wall)
    if args.loader_rows:
        big = tiled(dataset(args.data, max(args.sizes)), args.loader_rows)
        wall, peak, out = measured([sys.executable, "-c", LOAD, str(big)])
        rows, load_s = out.split()
        size_mb = big.stat().st_size / 1e6
        print(f"load_dataset {rows} rows ({size_mb:.0f} MB): {float(load_s):.2f} s "
              f"(process {wall:.1f} s incl. imports)  peak {peak:.0f} MB")


if __name__ == "__main__":
    main()
