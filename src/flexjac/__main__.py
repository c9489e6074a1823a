"""``python -m flexjac``: the same as the ``flexjac`` command."""

import os

from flexjac._runtime.errors import exit_on_swallowed_interrupt

exit_on_swallowed_interrupt()  # before the imports below, where a Ctrl-C can be swallowed
try:
    from flexjac.cli.command import entry
except KeyboardInterrupt:  # Ctrl-C while the command line loads: the exit status of a Ctrl-C
    os._exit(130)

if __name__ == "__main__":
    entry()
