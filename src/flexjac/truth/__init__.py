"""Truth simulator: a geometrically exact elastica, independent of the model it judges."""
