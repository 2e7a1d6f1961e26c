"""Bundled vehicle models (YAML), installed as ftsizing._models."""
