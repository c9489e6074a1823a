"""Emit Python source that rebuilds CasADi SX functions on any CasADi from 3.6 on.

Serialized ``.casadi`` files only load on the CasADi version that wrote them,
which forced users to pin CasADi.  The text returned by :func:`emit` is a
self-contained Python module (importing only ``casadi``, lazily) whose
``build(name)`` replays each function's SX algorithm through CasADi's public
operators and functions, so the user's own CasADi builds the graph.

The op codes of the CasADi running *here* are resolved now, into the public
call that recreates each op (``OP_SQ`` becomes ``a * a``, which CasADi
simplifies back to ``sq``); the emitted text never contains an op code, so it
does not depend on how another version numbers its ops.
"""

from __future__ import annotations

import math
import re

import casadi as ca

# Public spelling of each supported op.  On CasADi 3.8 every spelling is
# simplified back to the very same op (tests/casadi/test_source.py checks this
# op by op), so the rebuilt graph is the original graph, not merely an
# equivalent one; 3.6 and 3.7 keep 2 * a as a product, the same double
# (docs/casadi-versions.md).  CasADi has no public sq/twice/inv/if_else_zero,
# hence the operator forms; TWICE is 2 * a, not a + a, because 3.8 turns
# (-u) + (-u) into -(2 * u), a different graph.
UNARY: dict[str, str] = {
    "NEG": "-{0}",
    "SQ": "{0} * {0}",
    "TWICE": "2 * {0}",
    "INV": "1 / {0}",
    "SQRT": "ca.sqrt({0})",
    "EXP": "ca.exp({0})",
    "LOG": "ca.log({0})",
    "SIN": "ca.sin({0})",
    "COS": "ca.cos({0})",
    "TAN": "ca.tan({0})",
    "ASIN": "ca.asin({0})",
    "ACOS": "ca.acos({0})",
    "ATAN": "ca.atan({0})",
    "SINH": "ca.sinh({0})",
    "COSH": "ca.cosh({0})",
    "TANH": "ca.tanh({0})",
    "ASINH": "ca.asinh({0})",
    "ACOSH": "ca.acosh({0})",
    "ATANH": "ca.atanh({0})",
    "FABS": "ca.fabs({0})",
    "FLOOR": "ca.floor({0})",
    "CEIL": "ca.ceil({0})",
    "SIGN": "ca.sign({0})",
    "ERF": "ca.erf({0})",
    "ERFINV": "ca.erfinv({0})",
    "NOT": "ca.logic_not({0})",
    "LOG1P": "ca.log1p({0})",
    "EXPM1": "ca.expm1({0})",
}
BINARY: dict[str, str] = {
    "ADD": "{0} + {1}",
    "SUB": "{0} - {1}",
    "MUL": "{0} * {1}",
    "DIV": "{0} / {1}",
    "POW": "ca.power({0}, {1})",
    "CONSTPOW": "ca.constpow({0}, {1})",
    "ATAN2": "ca.atan2({0}, {1})",
    "FMIN": "ca.fmin({0}, {1})",
    "FMAX": "ca.fmax({0}, {1})",
    "FMOD": "ca.fmod({0}, {1})",
    "COPYSIGN": "ca.copysign({0}, {1})",
    "HYPOT": "ca.hypot({0}, {1})",
    "REMAINDER": "ca.remainder({0}, {1})",
    "LT": "{0} < {1}",
    "LE": "{0} <= {1}",
    "EQ": "{0} == {1}",
    "NE": "{0} != {1}",
    "AND": "ca.logic_and({0}, {1})",
    "OR": "ca.logic_or({0}, {1})",
    # if_else(c, a, 0) is if_else_zero(c, a) + if_else_zero(!c, 0); CasADi folds the
    # second term to 0 and the sum to its first term, leaving the one op.
    "IF_ELSE_ZERO": "ca.if_else({0}, {1}, 0)",
}


class UnsupportedFunction(ValueError):
    """A function the emitter cannot rebuild faithfully (MX, sparse, unknown op, ...)."""


def _op_table() -> dict[int, tuple[str, int, str]]:
    """Op code of the running CasADi -> (name, arity, template); names absent here are skipped."""
    table = {}
    for arity, templates in ((1, UNARY), (2, BINARY)):
        for name, template in templates.items():
            code = getattr(ca, "OP_" + name, None)
            if code is not None:
                table[int(code)] = (name, arity, template)
    return table


def _op_names() -> dict[int, str]:
    return {int(getattr(ca, n)): n for n in sorted(dir(ca)) if n.startswith("OP_")}


def constant_literal(value: float) -> str:
    """Python text that evaluates to exactly ``value`` (repr round-trips; inf/nan spelled out)."""
    if math.isnan(value):
        return 'float("nan")'
    if math.isinf(value):
        return 'float("inf")' if value > 0 else '-float("inf")'
    return repr(float(value))


def _identifier(name: str) -> str:
    return re.sub(r"\W", "_", name)


def _check_shapes(f: ca.Function) -> None:
    if not f.is_a("SXFunction"):
        raise UnsupportedFunction(f"{f.name()}: only SX functions can be emitted "
                                  f"(this one is a {f.class_name()}); build it with casadi.SX")
    for kind, n, sparsity, label in (("input", f.n_in(), f.sparsity_in, f.name_in),
                                     ("output", f.n_out(), f.sparsity_out, f.name_out)):
        for i in range(n):
            sp = sparsity(i)
            if not sp.is_dense():
                raise UnsupportedFunction(
                    f"{f.name()}: {kind} {label(i)!r} is sparse ({sp.nnz()} nonzeros in "
                    f"{sp.size1()}x{sp.size2()}); only dense inputs and outputs are supported")


def _body(f: ca.Function, table: dict[int, tuple[str, int, str]], names: dict[int, str]) -> list[str]:
    """The builder's statements: one line per instruction, SSA variables v<k>."""
    op_input, op_output, op_const = int(ca.OP_INPUT), int(ca.OP_OUTPUT), int(ca.OP_CONST)
    lines = []
    for i in range(f.n_in()):
        sp = f.sparsity_in(i)
        lines.append(f"i{i} = ca.SX.sym({f.name_in(i)!r}, {sp.size1()}, {sp.size2()})")
    slot: dict[int, str] = {}  # work-vector slot -> variable holding its current value
    outputs = [[None] * f.sparsity_out(i).nnz() for i in range(f.n_out())]

    def read(s: int, k: int) -> str:
        if s not in slot:
            raise UnsupportedFunction(f"{f.name()}: instruction {k} reads work slot {s} before it is set")
        return slot[s]

    for k in range(f.n_instructions()):
        code = int(f.instruction_id(k))
        ins, outs = list(f.instruction_input(k)), list(f.instruction_output(k))
        var = f"v{k}"
        if code == op_input:
            lines.append(f"{var} = i{ins[0]}[{ins[1]}]")
            slot[outs[0]] = var
        elif code == op_const:
            lines.append(f"{var} = ca.SX({constant_literal(f.instruction_constant(k))})")
            slot[outs[0]] = var
        elif code == op_output:
            outputs[outs[0]][outs[1]] = read(ins[0], k)
        elif code in table:
            name, arity, template = table[code]
            if len(ins) != arity or len(outs) != 1:
                raise UnsupportedFunction(f"{f.name()}: instruction {k} (OP_{name}) has {len(ins)} "
                                          f"operands and {len(outs)} results, expected {arity} and 1")
            lines.append(f"{var} = " + template.format(*(read(s, k) for s in ins)))
            slot[outs[0]] = var
        else:
            raise UnsupportedFunction(
                f"{f.name()}: instruction {k} uses {names.get(code, f'op code {code}')}, which "
                "derive/codegen/emit_casadi.py cannot rebuild; add its public spelling to UNARY or BINARY")
    results = []
    for i, nz in enumerate(outputs):
        if any(v is None for v in nz):
            raise UnsupportedFunction(f"{f.name()}: output {f.name_out(i)!r} has nonzeros no "
                                      "instruction writes")
        rows, cols = f.sparsity_out(i).size()
        if not nz:
            results.append(f"ca.SX({rows}, {cols})")
        elif cols == 1:
            results.append(f"ca.vertcat({', '.join(nz)})")
        else:  # nonzeros of a dense matrix are column-major, as reshape reads them
            results.append(f"ca.reshape(ca.vertcat({', '.join(nz)}), {rows}, {cols})")
    lines.append(f"return ca.Function({f.name()!r}, [{', '.join(f'i{i}' for i in range(f.n_in()))}], "
                 f"[{', '.join(results)}], {f.name_in()!r}, {f.name_out()!r})")
    return lines


def op_coverage_function(name: str = "emit_all_ops") -> ca.Function:
    """An SX function using every op of UNARY and BINARY at least once, in a safe domain.

    Built from the op codes of the running CasADi (not from the public
    spellings) so that rebuilding it checks each spelling against the op it
    stands for.  Inputs: x in (0, 1) (every unary op is defined there; ACOSH
    gets 1 + x) and y in (1, 2).
    """
    x, y = ca.SX.sym("x"), ca.SX.sym("y")
    out = []
    for op in UNARY:
        if hasattr(ca, "OP_" + op):
            out.append(ca.SX.unary(getattr(ca, "OP_" + op), 1 + x if op == "ACOSH" else x))
    for op in BINARY:
        if hasattr(ca, "OP_" + op):
            # a constant exponent, or CasADi makes CONSTPOW a POW (and an integer one a product)
            second = ca.SX(-1.5) if op == "CONSTPOW" else y
            out.append(ca.SX.binary(getattr(ca, "OP_" + op), x, second))
            # y - 1 and x are both in (0, 1): comparisons and min/max go either way
            out.append(ca.SX.binary(getattr(ca, "OP_" + op), y - 1, x))
    return ca.Function(name, [x, y], [ca.vertcat(*out)], ["x", "y"], ["out"])


def emit(functions: list[ca.Function], stamp: str, *, builder: str = "build",
         about: tuple[str, ...] | None = None) -> str:
    """Text of one Python module whose ``build(name)`` rebuilds each of ``functions``.

    Raises :class:`UnsupportedFunction` (naming the function and the op) for MX
    functions, sparse inputs or outputs, duplicate names and ops without a
    public spelling.  The same functions give byte-identical text.  ``builder``
    names that function and ``about`` replaces the docstring's description, for a
    module that builds on these functions (derive/codegen/templates/named_api.py.in).
    """
    table, names = _op_table(), _op_names()
    seen: set[str] = set()
    for f in functions:
        _check_shapes(f)
        if f.name() in seen or _identifier(f.name()) in {_identifier(s) for s in seen}:
            raise UnsupportedFunction(f"{f.name()}: two functions share this name")
        seen.add(f.name())
    bodies = [_body(f, table, names) for f in functions]
    width = max((len(f.name()) for f in functions), default=0)
    # the stamp goes into a docstring: keep it literal (backslashes) and closed (triple quotes)
    about = about if about is not None else (
        "Rebuilds CasADi SX functions from source on the installed CasADi (3.6 or newer),",
        "replaying each function's algorithm through public CasADi calls.  Serialized",
        ".casadi files load only on the CasADi that wrote them; this module does not",
        "depend on the CasADi version that emitted it.")
    out = ['"""' + stamp.replace("\\", "\\\\").replace('"""', "'''"), "", *about, "",
           "Functions (operations = CasADi instructions):"]
    out += [f"  {f.name():<{width}}  {f.n_instructions()} operations" for f in functions]
    out += ['"""', "", "# ruff: noqa", "",
            "NAMES = (", *(f"    {f.name()!r}," for f in functions), ")", ""]
    for f, body in zip(functions, bodies):
        out += ["", f"def _build_{_identifier(f.name())}():",
                f'    """{f.name()}: {f.n_instructions()} operations."""', "    import casadi as ca", ""]
        out += ["    " + line for line in body]
        out.append("")
    out += ["", "_BUILDERS = {", *(f"    {f.name()!r}: _build_{_identifier(f.name())}," for f in functions),
            "}", "", "",
            f"def {builder}(name):",
            '    """The casadi.Function called name, rebuilt on the installed CasADi."""',
            "    try:",
            "        builder = _BUILDERS[name]",
            "    except KeyError:",
            '        raise KeyError(f"no function {name!r} here; known: {NAMES}") from None',
            "    return builder()", ""]
    return "\n".join(out)
