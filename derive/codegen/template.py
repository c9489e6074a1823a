"""The fixed C of the generated files, kept as C in derive/codegen/templates/*.in.

A template is the file as it is generated, but for placeholders ``@name@`` (the convention of
CMake's configure_file): a value (a symbol prefix, a threshold, a count) or a block of
generated lines (an enum's entries, a switch's cases, a function printed from SymPy).  The
fixed code around them stays readable and greppable as C, instead of living in a Python
f-string with doubled braces.  :func:`render` refuses a placeholder without a value and a
value without a placeholder, so a template and its caller cannot drift apart silently.
"""

from __future__ import annotations

import re
from pathlib import Path

TEMPLATES = Path(__file__).resolve().parent / "templates"
_PLACEHOLDER = re.compile(r"@([a-z][a-z0-9_]*)@")


def render(template: str, /, **values) -> str:
    """The text of templates/``template`` with every ``@key@`` replaced by ``str(values[key])``."""
    text = (TEMPLATES / template).read_text()
    wanted = set(_PLACEHOLDER.findall(text))
    if wanted != set(values):
        raise KeyError(f"template {template}: placeholders without a value {sorted(wanted - set(values))}, "
                       f"values without a placeholder {sorted(set(values) - wanted)}")
    return _PLACEHOLDER.sub(lambda m: str(values[m.group(1)]), text)
