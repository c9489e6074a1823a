"""The build cache of the compiled libraries (flexjac._runtime.build.cached_build) under
damage and hostile states.

Promises checked: loading a model never waits forever on a lock another process holds (a
bounded wait, then an error naming the lock file and what to do); a record that is not
UTF-8, or a library that is a link to /dev/zero, is rebuilt (the link replaced, the device
never read); a folder where the library or the lock should be is an error naming that
path; a read-only cache that holds an intact build is used as it is; FLEXJAC_SIMD with a
bad value says the value is invalid and lists the valid ones.  The compile step is a stub
that writes bytes: these are the cache's rules, not the compiler's.
"""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest

from flexjac._runtime import build
from flexjac._runtime.errors import BuildError

SUFFIX = build.sysconfig.get_config_var("EXT_SUFFIX") or ".so"
PAYLOAD = b"\x7fELF not really a library, but bytes to hash\n"


@pytest.fixture
def cache(tmp_path, monkeypatch) -> Path:
    folder = tmp_path / "cache"
    folder.mkdir()
    monkeypatch.setenv("FLEXJAC_CACHE_DIR", str(folder))
    return folder


def stub(calls: list):
    def compile_into(out: Path) -> None:
        calls.append(out)
        out.write_bytes(PAYLOAD)
    return compile_into


def fill(cache: Path, module: str = "_m") -> Path:
    calls: list = []
    target = build.cached_build(module, stub(calls), "stub")
    assert calls and target == cache / f"{module}{SUFFIX}" and target.read_bytes() == PAYLOAD
    return target


def test_a_lock_held_by_another_process_is_waited_for_a_bounded_time(cache, monkeypatch):
    """A stuck lock (another process holds it and never lets go): the first user gives up
    after FLEXJAC_LOCK_TIMEOUT s with an error that names the lock file and what to do."""
    lock = cache / "_m.lock"
    holder = subprocess.Popen([sys.executable, "-c", textwrap.dedent(f"""
        import fcntl, sys, time
        fh = open({str(lock)!r}, "a+")
        fcntl.flock(fh, fcntl.LOCK_EX)
        print("held", flush=True)
        time.sleep(60)
    """)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        monkeypatch.setenv("FLEXJAC_LOCK_TIMEOUT", "0.5")
        outcome: list = []

        def first_use():  # in a thread: a wait without bound fails the test, not hangs it
            t0 = time.monotonic()
            try:
                build.cached_build("_m", stub([]), "stub")
                outcome.append(("built", time.monotonic() - t0))
            except BuildError as exc:
                outcome.append((exc, time.monotonic() - t0))

        user = threading.Thread(target=first_use, daemon=True)
        user.start()
        user.join(timeout=20)
    finally:
        holder.kill()
        holder.wait()
    user.join(timeout=20)
    assert outcome and isinstance(outcome[0][0], BuildError), f"no bounded wait: {outcome}"
    err, waited = outcome[0]
    assert 0.4 < waited < 10
    message = str(err)
    assert str(lock) in message and "FLEXJAC_LOCK_TIMEOUT" in message
    assert "delete the lock file" in message and "fuser" in message
    # the holder gone, the same call builds
    assert build.cached_build("_m", stub([]), "stub").read_bytes() == PAYLOAD


def test_the_lock_wait_has_a_documented_default_and_refuses_nonsense(monkeypatch):
    monkeypatch.delenv("FLEXJAC_LOCK_TIMEOUT", raising=False)
    assert build.lock_wait_s() == build.DEFAULT_LOCK_WAIT_S
    assert "DEFAULT_LOCK_WAIT_S" in build.__doc__ and "FLEXJAC_LOCK_TIMEOUT" in build.__doc__
    for bad in ("soon", "0", "-1", "inf", "nan"):
        monkeypatch.setenv("FLEXJAC_LOCK_TIMEOUT", bad)
        with pytest.raises(BuildError, match="FLEXJAC_LOCK_TIMEOUT"):
            build.lock_wait_s()


def test_an_intact_build_is_loaded_without_compiling(cache):
    fill(cache)
    calls: list = []
    build.cached_build("_m", stub(calls), "stub")
    assert calls == []


def test_a_record_that_is_not_utf8_is_rebuilt(cache):
    fill(cache)
    (cache / "_m.sha256").write_bytes(b"\xff\xfe\x00garbage")
    calls: list = []
    build.cached_build("_m", stub(calls), "stub")
    assert len(calls) == 1
    assert (cache / "_m.sha256").read_text().strip() == build._digest(cache / f"_m{SUFFIX}")


def in_bounded_child(code: str, cache: Path) -> subprocess.CompletedProcess:
    """``code`` in a child with 1 GiB of address space and 60 s: an unbounded read there is a
    failed test here, not an exhausted machine."""
    prelude = textwrap.dedent("""
        import resource
        resource.setrlimit(resource.RLIMIT_AS, (1 << 30, 1 << 30))
        from pathlib import Path
        from flexjac._runtime import build
        calls = []
        def stub(out):
            calls.append(out)
            out.write_bytes(b"library")
    """)
    return subprocess.run([sys.executable, "-c", prelude + textwrap.dedent(code)],
                          capture_output=True, text=True, timeout=60,
                          env=dict(os.environ, FLEXJAC_CACHE_DIR=str(cache)))


@pytest.mark.parametrize("which", ["library", "record"])
def test_a_file_linked_to_dev_zero_is_replaced_not_read(cache, which):
    """Reading /dev/zero never ends: a library or record that is a link to it is not a
    regular file, so the build is made again (the link replaced), nothing read from it."""
    target = fill(cache)
    link = target if which == "library" else cache / "_m.sha256"
    link.unlink()
    link.symlink_to("/dev/zero")
    proc = in_bounded_child("""
        target = build.cached_build("_m", stub, "stub")
        print(len(calls), target.read_bytes().decode())
    """, cache)
    assert proc.returncode == 0, proc.stderr[-1500:]
    assert proc.stdout.split() == ["1", "library"]
    assert not link.is_symlink()
    assert build._recorded(cache / "_m.sha256") == build._digest(target)


def test_a_folder_where_the_library_should_be_is_named(cache):
    (cache / f"_m{SUFFIX}").mkdir()
    with pytest.raises(BuildError) as err:
        build.cached_build("_m", stub([]), "stub")
    assert str(cache / f"_m{SUFFIX}") in str(err.value) and "folder" in str(err.value)


def test_a_folder_where_the_lock_should_be_is_named(cache):
    (cache / "_m.lock").mkdir()
    with pytest.raises(BuildError) as err:
        build.cached_build("_m", stub([]), "stub")
    assert str(cache / "_m.lock") in str(err.value) and "folder" in str(err.value)


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into a read-only folder anyway")
def test_a_read_only_cache_with_an_intact_build_is_used(cache):
    fill(cache)
    cache.chmod(stat.S_IRUSR | stat.S_IXUSR)
    try:
        calls: list = []
        assert build.cached_build("_m", stub(calls), "stub").read_bytes() == PAYLOAD
        assert calls == []
    finally:
        cache.chmod(stat.S_IRWXU)


def test_an_intact_build_is_used_before_the_cache_is_probed_for_writing(cache, monkeypatch):
    """The same promise where the test runs as root (which a read-only mode does not stop):
    an intact build never asks for a writable cache."""
    fill(cache)

    def refuse():
        raise BuildError("not writable")

    monkeypatch.setattr(build, "_writable_cache", refuse)
    assert build.cached_build("_m", stub([]), "stub").read_bytes() == PAYLOAD


def test_a_generated_source_linked_to_dev_zero_is_refused_by_name(tmp_path, cache):
    source = tmp_path / "model.c"
    source.symlink_to("/dev/zero")
    proc = in_bounded_child(f"""
        try:
            build.check_source(Path({str(source)!r}), "0" * 64)
        except build.StaleBuildError as exc:
            print(exc)
    """, cache)
    assert proc.returncode == 0, proc.stderr[-1500:]
    assert f"{source}: not a generated C file" in proc.stdout


@pytest.mark.parametrize("value", ["bogus", "AVX2"])
def test_a_bad_flexjac_simd_names_the_variable_and_the_valid_values(value):
    """Not 'delete the cache file': the setting is wrong, and the message says which values
    are right (one line from the CLI, exit 2)."""
    proc = subprocess.run([sys.executable, "-m", "flexjac", "info"], capture_output=True,
                          text=True, timeout=120, env=dict(os.environ, FLEXJAC_SIMD=value))
    assert proc.returncode == 2, proc.stderr[-2000:]
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in proc.stderr
    assert f"FLEXJAC_SIMD={value!r} is not a valid value" in lines[0]
    assert "baseline, avx2, avx512" in lines[0] and "delete" not in lines[0]
