"""``python -m flexjac.cli``: the ``flexjac`` command."""

import os

try:
    from flexjac.cli.command import entry
except KeyboardInterrupt:  # Ctrl-C while the command line loads: the exit status of a Ctrl-C
    os._exit(130)

entry()
