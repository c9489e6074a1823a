"""Survivors of `make mutation-sample` in cli/ and demo.py, each killed here by a check of the
stated behaviour (docs/testing.md, "## Mutation")."""

from __future__ import annotations

import os
import subprocess
import sys


def test_hard_exit_flushes_what_was_written_before_it_ends():
    """hard_exit ends without finalizing the interpreter, but flushes stdout and stderr first:
    text written to a pipe (block-buffered) just before it still reaches the reader, and the
    exit code is the one given."""
    code = ("import sys; from flexjac.cli.command import hard_exit; "
            "sys.stdout.write('out-text'); sys.stderr.write('err-text'); hard_exit(3)")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}  # a pipe is buffered
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60,
                          env=env)
    assert (proc.returncode, proc.stdout, proc.stderr.endswith("err-text")) == (3, "out-text", True)


def test_the_demo_prints_the_flexion_jacobian_under_its_heading():
    """`make demo`'s bent configuration prints the flexion Jacobian J_i (a 2x2 array) on the lines
    after its heading."""
    from flexjac.demo import bent_configuration

    lines: list[str] = []
    bent_configuration(lines.append)
    block = next(t for t in lines if t.startswith("  flexion Jacobian J_i"))
    heading, *rows = block.splitlines()
    assert heading.endswith("d p_t / d p_w:") and len(rows) == 2 and rows[0].startswith("[[")


def test_diagnose_help_states_the_draws_bound_that_diagnose_enforces():
    """`flexjac diagnose --help` states the largest --draws; the command line keeps its own copy
    (it does not import diagnose to print help), which must be the bound diagnose enforces."""
    from flexjac.cli import diagnose as cli_diagnose
    from flexjac.diagnose import sanity

    assert cli_diagnose.MAX_DRAWS == sanity.MAX_DRAWS


def test_the_simulate_table_has_one_row_per_cycle_in_mm(capsys):
    """`flexjac simulate --steps 3` prints its trajectory: a header, then cycles 0..3 (the start
    and three steps), each with the true and the measured error in mm, the same numbers as the
    JSON record's metres (here both from one run: the table and --json - on stderr/stdout)."""
    import json

    from flexjac.cli.command import main as cli_main

    assert cli_main(["simulate", "--steps", "3", "--noise", "none", "--json", "-"]) == 0
    captured = capsys.readouterr()
    record = json.loads(captured.out)
    rows = [line.split() for line in captured.err.splitlines() if line and not line.startswith("#")]
    assert rows[0][:3] == ["cycle", "true", "error"]
    cycles = rows[1:]
    assert [int(r[0]) for r in cycles] == [0, 1, 2, 3]
    for k, r in enumerate(cycles):
        assert abs(float(r[1]) - 1e3 * record["error_m"][k]) < 1e-6


def test_simulate_states_the_noise_metric_unless_nothing_uses_it(capsys):
    """`flexjac simulate` prints the worst-case ||G|| over the noise-box vertices (the paper's
    convergence test of the flexion controller) whenever there is noise or the controller is
    the flexion one; a noise-free lever run has nothing to judge and prints no such line."""
    from flexjac.cli.command import main as cli_main

    def metric_line(*extra):
        assert cli_main(["simulate", "--steps", "1", *extra]) == 0
        return "# worst-case ||G||" in capsys.readouterr().out

    assert metric_line("--noise", "none")  # the flexion controller, noise-free
    assert metric_line("--noise", "worst-vertex", "--controller", "lever")
    assert not metric_line("--noise", "none", "--controller", "lever")
