"""The boxes of the sizing paper's XDSM (Fig. 2) and of its constraint form, one module each.

Every module holds the OpenMDAO component(s) of one box, a thin wrapper over the
numeric core (:mod:`ftsizing.controllability`, :mod:`ftsizing.sizing`) and the
OpenMDAO-free laws of :mod:`ftsizing.mdao.disciplines`. The groups that connect
them are in :mod:`ftsizing.mdao.groups`.
"""
