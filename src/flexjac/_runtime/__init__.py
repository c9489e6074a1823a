"""The private runtime beneath every feature: artifact loading and checking, backends, builds,
C entries, input checks, errors, constants, quaternions, output rules.  It imports no feature
(the import-boundary check of ``make lint`` holds it to that)."""
