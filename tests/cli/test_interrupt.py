"""Ctrl-C into a running command: exit status 130, a clean end, at any moment.

Promise checked (the exit codes of flexjac.cli): one SIGINT into `python -m flexjac
reproduce` ends it with exit status 130, never a "Fatal Python error" (an abort, 134), never
death by the signal itself (-2: CPython's answer when the interrupt hit code an import ran
through PyRun_String, even though the command caught it), never exit 1 (an extension's
"initialization failed" when the interrupt hit its import), and never a traceback.  The
interrupts land at random moments over the imports, the model's loading and the first
studies (C loops that release the GIL), two children at a time to keep the test short.
"""

from __future__ import annotations

import random
import signal
import subprocess
import sys
import time
from pathlib import Path

TRIES = 30
DELAY_S = (0.2, 2.2)
# an interrupt inside the interpreter's own start-up (site.py, before any flexjac code runs)
# is CPython's to report; such a try is drawn again
STARTUP = ("init_import_site", "<frozen site>")


def _start(out, delay: float) -> tuple[subprocess.Popen, float]:
    # a command typed at a terminal has SIGINT's default action; a test run started in the
    # background by a shell (`make test &`, nohup) ignores SIGINT, and an ignored signal is
    # inherited through exec, so the child would never see the Ctrl-C this test sends
    proc = subprocess.Popen([sys.executable, "-m", "flexjac", "reproduce", "--quick", "--quiet",
                             "--force", "--out", str(out)],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    return proc, delay


def test_one_ctrl_c_into_reproduce_exits_130_at_any_moment(tmp_path):
    rng = random.Random(24)
    results: list[tuple[float, int, str]] = []
    attempts = 0
    while len(results) < TRIES and attempts < 2 * TRIES:
        batch = []
        for _ in range(2):
            attempts += 1
            delay = rng.uniform(*DELAY_S)
            batch.append(_start(tmp_path / f"run{attempts}", delay))
        t0 = time.monotonic()
        for proc, delay in sorted(batch, key=lambda b: b[1]):
            time.sleep(max(0.0, delay - (time.monotonic() - t0)))
            proc.send_signal(signal.SIGINT)
        for proc, delay in batch:
            try:
                _, err = proc.communicate(timeout=60)
            except subprocess.TimeoutExpired:
                proc.kill()
                _, err = proc.communicate()
                err = "did not end within 60 s after SIGINT\n" + err
            if any(mark in err for mark in STARTUP):
                continue
            results.append((delay, proc.returncode, err))
        # the first unclean end fails the test at once: the other tries could only add more of
        # the same, and a broken build would otherwise wait out 30 of them
        bad = [(round(d, 2), rc, err[-600:]) for d, rc, err in results
               if rc != 130 or "Fatal Python error" in err or "Traceback" in err]
        assert not bad, f"{len(bad)} of {len(results)} interrupts did not end cleanly: {bad[:3]}"
    assert len(results) >= TRIES, f"only {len(results)} tries reached flexjac's code"


def _failing_info(monkeypatch, exc: BaseException) -> None:
    import flexjac.cli.info as info

    def describe(model=None):
        raise exc

    monkeypatch.setattr(info, "describe", describe)


def test_an_import_failed_by_the_interrupt_is_130(monkeypatch, capsys):
    """A Ctrl-C inside an extension module's init surfaces as ImportError("initialization
    failed") with the KeyboardInterrupt as its context: still the exit status of a Ctrl-C."""
    from flexjac.cli.command import main

    try:
        try:
            raise KeyboardInterrupt
        except KeyboardInterrupt:
            raise ImportError("initialization failed")  # noqa: B904 (as an extension's init does)
    except ImportError as caught:
        exc = caught
    _failing_info(monkeypatch, exc)
    assert main(["info"]) == 130
    assert "Traceback" not in capsys.readouterr().err


def test_a_compiled_part_refusing_flexjac_simd_is_one_line(monkeypatch, capsys):
    """Any compiled part (the 3-D loop's too) that refuses $FLEXJAC_SIMD on import: one line
    naming the variable and the valid values, exit 2."""
    from flexjac.cli.command import main

    monkeypatch.setenv("FLEXJAC_SIMD", "bogus")
    _failing_info(monkeypatch, ImportError("FLEXJAC_SIMD=bogus: no such SIMD variant on this CPU"))
    assert main(["info"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "FLEXJAC_SIMD='bogus' is not a valid value" in err[0]
    assert "baseline, avx2, avx512" in err[0]


def _interrupted_import(*_args, **_kwargs):
    """What an import hit by Ctrl-C inside an extension's init raises: an ImportError whose
    context is the KeyboardInterrupt."""
    try:
        raise KeyboardInterrupt
    except KeyboardInterrupt:
        raise ImportError("initialization failed") from None


def _interrupted_import_chained(*_args, **_kwargs):
    try:
        raise KeyboardInterrupt
    except KeyboardInterrupt as exc:
        raise ImportError("initialization failed") from exc


def test_an_interrupted_import_of_a_compiled_part_is_not_taken_for_a_missing_one(monkeypatch):
    """Promise: Ctrl-C ends a command with 130. Each fallback for a compiled part that is not
    there (build it, use another path) must not swallow an interrupt that reached it as an
    ImportError: the command then ran to its end and exited 0 (seen once in 30 tries of the
    random-moment test above)."""
    import importlib

    import pytest

    from flexjac._runtime import backend, batch_build, build
    from flexjac._runtime import errors as E
    from flexjac.wrench import api as wrench_api

    assert E.interrupted(ImportError("x")) is False
    artifact = backend._artifact.load(backend._artifact.shipped(backend._artifact.PAPER))
    paper = backend.load()  # the compiled paper model, loaded before any import is faked
    for fake in (_interrupted_import, _interrupted_import_chained):
        with pytest.raises(ImportError) as info:
            fake()
        assert E.interrupted(info.value)
        monkeypatch.setattr(importlib, "import_module", fake)
        with pytest.raises(KeyboardInterrupt):
            backend._prebuilt(artifact)
        with pytest.raises(KeyboardInterrupt):
            backend._casadi()
        monkeypatch.undo()
    monkeypatch.setattr(importlib, "import_module", _interrupted_import)
    with pytest.raises(KeyboardInterrupt):
        batch_build.load(paper)
    monkeypatch.setattr(importlib.util, "module_from_spec", _interrupted_import)
    with pytest.raises(KeyboardInterrupt):
        build.load_extension("_flexjac_never_built", Path("/nonexistent/x.so"), "0" * 64)
    monkeypatch.undo()
    import builtins

    real_import = builtins.__import__
    for failure, expected in ((_interrupted_import, KeyboardInterrupt), (_missing, None)):
        def fake(name, globals=None, locals=None, fromlist=(), level=0, failure=failure):
            if fromlist and "_wrench_fast" in fromlist:
                failure()
            return real_import(name, globals, locals, fromlist, level)

        monkeypatch.setattr(builtins, "__import__", fake)
        if expected is None:
            assert wrench_api._load_fast() is False  # a part really missing: still a fallback
        else:
            with pytest.raises(expected):
                wrench_api._load_fast()
        monkeypatch.undo()


def _missing(*_args, **_kwargs):
    raise ImportError("No module named 'flexjac._wrench_fast'")
