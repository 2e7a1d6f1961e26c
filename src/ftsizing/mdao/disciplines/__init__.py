"""The physics of the loop, free of OpenMDAO: geometry, weight, aerodynamics, fault-tolerance margins.

* :mod:`~ftsizing.mdao.disciplines.physics`: initial sizing of the effectors
  (geometry), their masses (weight), the drag polar (aerodynamics);
* :mod:`~ftsizing.mdao.disciplines.calibration`: the coefficients fixed once so
  that the initial design reproduces the vehicle (eq 34-37 against eq 83);
* :mod:`~ftsizing.mdao.disciplines.margins`: the exact authority index of every
  failure case and its gradient, carried back to the effectiveness arrays.

The boxes of :mod:`ftsizing.mdao.boxes` call these functions; so does the set-up
(:mod:`ftsizing.mdao.design`).
"""
