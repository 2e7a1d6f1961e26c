"""FAST-OAD plug-in of ftsizing.

Declared in ``pyproject.toml`` as the entry point ``ftsizing = "ftsizing.plugin"``
of the group ``fastoad.plugins``. FAST-OAD finds its sub-packages by name:

``models``
    the registered systems, ids ``ftsizing.<box>`` (``fastoad list_modules``);
``configurations``
    ``fault_tolerant_sizing.yaml`` (the loop of the sizing paper's Fig. 2,
    ``fastoad eval``), ``fault_tolerant_sizing_optim.yaml`` (the loop, MTOW
    against the VTOL rotor arms, COBYLA) and ``fault_tolerant_design_optim.yaml``
    (the constraint form: MTOW against the lift-rotor arm, VTOL T/W and fin area
    subject to the exact-index margins, SLSQP with analytic derivatives);
``source_data_files``
    the inputs of the paper case study (``fastoad gen_inputs CONF SOURCE``).

With the ``[fastuav]`` extra: the package :mod:`ftsizing.plugin.fastuav` (the FAST-UAV
multirotor and hybrid VTOL adapters, registered as ``ftsizing.fastuav.*`` systems, and
:mod:`ftsizing.plugin.fastuav.files`, FAST-UAV's files in the installed package),
``fastuav_m600_fault_tolerance.yaml`` and
``fastuav_hybrid_fault_tolerance.yaml`` (docs/fastuav.md).
"""
