"""FAST-OAD plug-in of ftsizing (systems registered under ``ftsizing.*``)."""
