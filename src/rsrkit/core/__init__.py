"""rsrkit's core: the parts that every front end builds on (model input and output first)."""
