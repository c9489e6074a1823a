"""flexjac's tests, one package per feature (docs/architecture.md).

Each folder is a package so that a file name may repeat across features (planar/test_entry.py,
threed/test_entry.py, wrench/test_entry.py): pytest imports each file by its dotted name from
the repository root.  No test file imports another; what several share is in tests/support/.
"""
