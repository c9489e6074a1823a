"""Effects beyond the paper's model: effects (the catalogue of the dataset contract), models
(a model.toml's specialized artifact, generated/catalogue), user_effects (effects a user
writes, flexjac diagnose --effects)."""
