"""``flexjac regenerate MODEL.toml``, the implementation (the parser: flexjac.cli.regenerate).

What ``make regenerate MODEL=...`` does in a checkout, from any installation with the
``derive`` extra: derive MODEL.toml's model (``python -m flexjac._derive --model``, in a child
process: flexjac._runtime.derivation) into the generated/ folder beside it, then load it with
flexjac.load_model, which compiles its C into the build cache (flexjac._runtime.build), so
that a wheel user, who has no ``make install`` step, gets a built model and any compiler
error now rather than at the first call.  The result line goes to stdout (to stderr with
``--json -``), the progress to stderr.
"""

from __future__ import annotations

import argparse
import inspect
import re
import subprocess
import sys
import time

from flexjac._runtime import derivation
from flexjac.cli.conventions import UserError, json_to_stdout, messenger, write_json
from flexjac.effects import load_model, read_model_toml


def _child_error(proc: subprocess.CompletedProcess) -> str:
    """The derivation's own one-line message (its last stderr line, its prefix dropped)."""
    if proc.returncode < 0:
        return f"the derivation was ended by signal {-proc.returncode}"
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    if not lines:
        return f"the derivation exited {proc.returncode}"
    return re.sub(r"^(regenerate|check-generated|python -m \S+): error: ", "", lines[-1].strip())


def _load_built(path):
    """The specialized model of ``path``: ``trust=True`` where load_model has it (a model is
    evaluated through its own build only when asked; this command just derived that build
    from the user's own file)."""
    if "trust" in inspect.signature(load_model).parameters:
        return load_model(path, trust=True)
    return load_model(path)


def run(args: argparse.Namespace) -> int:
    """Derive and build the model of ``args.model`` (module docstring); 0 on success."""
    say = messenger(args, "regenerate")
    toml = args.model
    if not toml.is_file():
        raise UserError(f"{toml}: no such model file (flexjac diagnose writes DIR/model.toml)")
    read_model_toml(toml)  # a malformed file is refused in a second, before SymPy loads
    derive = derivation.locate("flexjac regenerate")
    out = toml.resolve().parent / "generated"
    argv = [*derive.argv, "--model", str(toml.resolve())]
    if args.trust:
        argv.append("--trust")
    say(f"deriving {toml} -> {out} (SymPy: 10 to 60 s)")
    t0 = time.perf_counter()
    # Ctrl-C: subprocess.run kills the child before the KeyboardInterrupt goes on
    proc = subprocess.run(argv, cwd=derive.cwd, capture_output=True, text=True)
    if proc.returncode != 0:
        message = _child_error(proc)
        raise UserError(message if str(toml.resolve()) in message else f"{toml}: {message}")
    derived = [line for line in proc.stdout.splitlines() if line.strip()]
    seconds = time.perf_counter() - t0
    say(f"derived in {seconds:.0f} s; building it (compiled into the build cache once)")
    model = _load_built(toml)
    if not model.specialized:
        raise UserError(f"regenerate {toml}: {out} was written but load_model does not use it "
                        "(was the model.toml edited meanwhile?)")
    result = {"model_toml": str(toml), "generated": str(out), "effects": list(model.effects),
              "specialized": model.specialized, "backend": model.backend.kind,
              "derive_seconds": round(seconds, 1), "derived": derived[-1] if derived else "",
              "derivation": str(derive.folder)}
    text = sys.stderr if json_to_stdout(args) else sys.stdout
    print(f"regenerated: {toml} -> {out} ({', '.join(result['effects']) or 'no effects'}; "
          f"{result['backend']} backend)", file=text)
    if args.json is not None:
        write_json(result, args.json)
    return 0
