title: Fault-tolerant sizing of the hybrid FW-VTOL, MTOW against the VTOL rotor arms

# Every ftsizing system reads the scenario named by its option "scenario" (a bundled
# name or a path): vehicle, failure cases, requirement, initial design and calibration.

module_folders:

input_file: ./problem_inputs.xml
output_file: ./problem_outputs.xml

# Derivative-free: K_max is a maximum over failure cases, MTOW is only piecewise smooth.
driver: om.ScipyOptimizeDriver(optimizer='COBYLA', tol=1.0e-3, maxiter=25)

model:
  # The XDSM loop: initial sizing -> effectiveness -> nominal trim -> XACAI per failure ->
  # sizing allocation (per case) -> K_max -> effector masses -> MTOW -> initial sizing.
  loop:
    nonlinear_solver: om.NonlinearBlockGS(maxiter=10, atol=1.0e-6, rtol=1.0e-8, iprint=0, err_on_non_converge=False)
    linear_solver: om.DirectSolver()
    initial_sizing:
      id: ftsizing.initial_effector_sizing
      scenario: paper_case_study
    effectiveness:
      id: ftsizing.control_effectiveness
      scenario: paper_case_study
    nominal_trim:
      id: ftsizing.nominal_trim
      scenario: paper_case_study
    xacai:
      id: ftsizing.xacai_per_failure
      scenario: paper_case_study
    sizing:
      id: ftsizing.sizing_allocation
      scenario: paper_case_study
    k_max:
      id: ftsizing.k_max
      scenario: paper_case_study
    mass:
      id: ftsizing.effector_mass
      scenario: paper_case_study
    mtow:
      id: ftsizing.mtow
      scenario: paper_case_study
  # After convergence: the rank check of every failure case on A' (eq 17-18).
  failure_rank:
    id: ftsizing.failure_trim_and_rank
    scenario: paper_case_study

# Where should the VTOL rotors go? Longer arms give more roll and pitch moment per newton,
# so the failure cases need smaller sizing factors, lighter rotors and a lower MTOW; the
# lateral arm is bounded by the half-span, the longitudinal one by the fuselage.
optimization:
  design_variables:
    - name: data:geometry:vtol:rotor:x_arm
      lower: 0.3
      upper: 0.6
    - name: data:geometry:vtol:rotor:y_arm
      lower: 0.2
      upper: 0.5
  objective:
    - name: data:weight:mtow
      scaler: 1.0
