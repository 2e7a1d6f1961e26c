"""Systems of ftsizing registered with FAST-OAD (ids ``ftsizing.*``).

FAST-OAD imports every module of this package when it loads the plug-in; the
registrations are in :mod:`ftsizing.plugin.models.systems`, the descriptions
of the variables in ``variable_descriptions.txt`` beside it.
"""
