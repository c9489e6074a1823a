"""Numbers the public API's signatures need, in a module that imports nothing (so that
``import flexjac`` and ``flexjac --help`` stay cheap until a function is called)."""

#: Default straight-shaft tolerance on |y_m'(L) - y_m'(0)| (dimensionless).
#: Below it the poses are treated as carrying no information about the port.
BENDING_TOL = 1e-9
#: Batches of at least this many rows use the SIMD loop (below it the scalar path is as fast).
BATCH_MIN_ROWS = 64
#: The default of the batch keyword ``workers`` (one thread).  The public calls test
#: ``workers is ONE_THREAD`` to skip its check on the common call: a shortcut only (any other
#: object, an equal one included, is checked by flexjac._runtime.batch_args.workers).
ONE_THREAD = 1

#: The package version (flexjac.__version__; pyproject.toml holds the same).
VERSION = "0.1.0"
