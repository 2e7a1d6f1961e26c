title: Fault-tolerant design of the hybrid FW-VTOL, MTOW against lift-rotor arm, VTOL T/W and fin area

# The constraint form of the XDSM (ftsizing.fault_tolerant_design): the current design (K = 1)
# gives the effectiveness, the exact authority index of every failure case and its margin
# index - alpha rho_ref, aggregated by KS; the masses (effectors, rotor arms sized on the thrust
# bending moment, tail structure, battery for the cruise drag of the arms and tails) close MTOW.
# Every derivative is analytic, so a gradient-based driver can be used.

module_folders:

input_file: ./problem_inputs.xml
output_file: ./problem_outputs.xml

driver: om.ScipyOptimizeDriver(optimizer='SLSQP', tol=1.0e-6, maxiter=100)

model:
  design:
    id: ftsizing.fault_tolerant_design
    scenario: paper_case_study
    # rho_ref held at the initial design's value: a fixed requirement, not one that moves
    # with the fin being optimised
    reference: input

# Longer arms give the VTOL rotors more pitch moment per newton (lower T/W, lighter rotors)
# but weigh more (tube sized on f * arm) and drag more (battery); a larger fin gives the
# rudder more authority but more mass, drag and a larger moment when the rudder locks.
optimization:
  design_variables:
    - name: data:geometry:vtol:rotor:x_arm
      lower: 0.3
      upper: 0.9
    - name: data:propulsion:vtol:thrust_to_weight
      lower: 1.0
      upper: 4.0
    - name: data:geometry:tail:vertical:surface
      lower: 0.015
      upper: 0.08
  constraints:
    - name: data:fault_tolerance:margin:ks
      lower: 0.0
  objective:
    - name: data:weight:mtow
      scaler: 1.0
