"""Models with effects beyond the paper's: the model file ``flexjac diagnose`` writes, the
effect models it loads, the large-deflection elastica and the lag of a tracker stream."""

from flexjac.effects.model import EffectModel, load_model
from flexjac.effects.model_file import ModelFileError, ModelToml, read_model_toml, write_model_toml

__all__ = ["EffectModel", "ModelFileError", "ModelToml", "load_model", "read_model_toml",
           "write_model_toml"]
