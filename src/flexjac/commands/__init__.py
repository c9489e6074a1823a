"""Parser definitions of the ``flexjac`` subcommands whose applications are heavy.

Importing ``flexjac.reproduce.cli`` or ``flexjac.diagnose.cli`` would run their packages'
``__init__`` (scipy, matplotlib); these modules import only argparse and ``flexjac.cli``,
and each ``func`` imports the application when the command runs (``--help`` stays fast).
"""
