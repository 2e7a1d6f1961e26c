"""Controllability under failures: facets, the compiled XACAI pass, indices, rank, trim, assessment."""
