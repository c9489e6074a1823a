"""``python -m flexjac.cli``: the ``flexjac`` command."""

import sys

from flexjac.cli.command import main

sys.exit(main())
