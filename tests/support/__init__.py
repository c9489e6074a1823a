"""What the tests share and are not tests themselves: the independent reference models, the
simulated sessions, the entry and docstring checks, the fuzz and wheel scripts, the C consumer.
Imported as ``tests.support.<module>`` (pyproject.toml's pytest ``pythonpath`` is the root)."""
