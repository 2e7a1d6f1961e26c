"""FAST-OAD plug-in of ftsizing.

Declared in ``pyproject.toml`` as the entry point ``ftsizing = "ftsizing.plugin"``
of the group ``fastoad.plugins``. FAST-OAD finds its sub-packages by name:

``models``
    the registered systems, ids ``ftsizing.<box>`` (``fastoad list_modules``);
``configurations``
    ``fault_tolerant_sizing.yaml`` (the loop of the sizing paper's Fig. 2,
    ``fastoad eval``) and ``fault_tolerant_sizing_optim.yaml`` (MTOW against
    the VTOL rotor arms, ``fastoad optim``);
``source_data_files``
    the inputs of the paper case study (``fastoad gen_inputs CONF SOURCE``).

With the ``[fastuav]`` extra: :mod:`ftsizing.plugin.fastuav` (the FAST-UAV adapter,
``ftsizing.fastuav.*`` systems), :mod:`ftsizing.plugin.fastuav_files` (FAST-UAV's files
in the installed package) and ``fastuav_m600_fault_tolerance.yaml`` (docs/fastuav.md).
"""
