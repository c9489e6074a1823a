"""``python -m flexjac``: the same as the ``flexjac`` command."""

import sys

from flexjac.cli.command import main

if __name__ == "__main__":
    sys.exit(main())
