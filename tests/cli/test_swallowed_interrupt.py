"""A Ctrl-C that the interpreter would swallow still ends the command with exit status 130.

Found by tests/cli/test_interrupt.py, which failed now and then: a SIGINT landing in a callback
CPython runs for itself (importlib's module-lock weakref callback during an import) cannot
propagate; CPython prints "Exception ignored in ... KeyboardInterrupt" with a traceback and
carries on, and `flexjac reproduce` then ran to its end and exited 0.  The promise (flexjac.cli):
one Ctrl-C ends a command with 130, without a traceback.  The swallowed interrupt is made here
without timing: a weakref callback that raises KeyboardInterrupt, as the signal would.
"""

from __future__ import annotations

import subprocess
import sys

SWALLOWED = """
import weakref
class Thing: pass
thing = Thing()
def callback(ref):
    raise KeyboardInterrupt  # what SIGINT raises when it lands in the callback
ref = weakref.ref(thing, callback)
del thing  # runs the callback: CPython reports the exception and carries on
print("carried on")
"""


def _run(prelude: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", prelude + SWALLOWED], capture_output=True, text=True,
                          timeout=60)


def test_without_the_hook_cpython_swallows_the_interrupt():
    """The failure this guards against, as CPython behaves: exit 0, the program went on."""
    proc = _run("")
    assert proc.returncode == 0 and "carried on" in proc.stdout
    assert "Exception ignored" in proc.stderr and "KeyboardInterrupt" in proc.stderr


def test_with_the_hook_a_swallowed_interrupt_ends_the_process_with_130():
    proc = _run("from flexjac._runtime.errors import exit_on_swallowed_interrupt\n"
                "print('before', flush=False)\nexit_on_swallowed_interrupt()\n")
    assert proc.returncode == 130, proc.stderr
    assert "carried on" not in proc.stdout and "before" in proc.stdout  # its output flushed
    assert "Traceback" not in proc.stderr and "Exception ignored" not in proc.stderr


def test_other_ignored_exceptions_are_still_reported():
    """Only a Ctrl-C ends the process: any other exception CPython cannot raise keeps its
    report (a bug in a finalizer must stay visible) and the program goes on."""
    proc = _run("from flexjac._runtime.errors import exit_on_swallowed_interrupt\n"
                "exit_on_swallowed_interrupt()\nKeyboardInterrupt = ValueError\n")
    assert proc.returncode == 0 and "carried on" in proc.stdout
    assert "Exception ignored" in proc.stderr and "ValueError" in proc.stderr


def test_the_command_line_runs_under_the_hook():
    """`python -m flexjac` (flexjac.__main__, which installs it before it imports the command
    line) and the console script's entry (flexjac.cli.command.entry) both run the command with
    the hook installed."""
    probe = ("import runpy, sys\n"
             "sys.argv = ['flexjac', '--version']\n"
             "try:\n"
             "    runpy.run_module({module!r}, run_name='__main__')\n"
             "except SystemExit:\n"
             "    pass\n"
             "print('hook:', sys.unraisablehook.__module__, file=sys.stderr)\n")
    for module in ("flexjac", "flexjac.cli.command"):
        proc = subprocess.run([sys.executable, "-c", probe.format(module=module)],
                              capture_output=True, text=True, timeout=60)
        assert "hook: flexjac._runtime.errors" in proc.stderr, (module, proc.stderr)
