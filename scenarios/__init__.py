"""Bundled scenarios (YAML), installed as ftsizing._scenarios."""
