"""The groups that connect the boxes.

* :mod:`~ftsizing.mdao.groups.sizing_loop`: :class:`FaultTolerantSizing`, the
  sizing paper's loop (Fig. 2), converged by NonlinearBlockGS;
* :mod:`~ftsizing.mdao.groups.fault_tolerant_design`: :class:`FaultTolerantDesign`,
  the constraint form of the same boxes, for a gradient-based driver.
"""
