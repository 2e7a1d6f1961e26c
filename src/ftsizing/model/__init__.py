"""What the user describes: vehicles, effectors, failures, scheduled vehicles, scenarios."""
