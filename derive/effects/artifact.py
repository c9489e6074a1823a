"""The parametric catalogue's artifact (generated/catalogue): every effect of the dataset
contract, its parameters as inputs (derive/effects/models.py), on the planar writer."""

from __future__ import annotations

from derive.planar.artifact import planar


def _specs() -> list:
    from derive.effects import models

    return models.parametric_catalogue()


#: No derivatives in its C: load_model compiles it on first use (derive/planar/artifact.py).
CATALOGUE = planar("catalogue", "flexjac_catalogue_", specs=_specs, differentiated=())
