title: FAST-UAV multirotor MDO (DJI M600) with single-rotor-loss tolerance in hover (ftsizing)

# FAST-UAV's multirotor_mdo.yaml problem (fastuav==0.2.0b0, the [fastuav] extra), run as
# it is, plus one ftsizing block: no connections, no renaming. Only the mission system
# differs: ftsizing.fastuav.mission is FAST-UAV's own mission builder, its file_path
# "fastuav::NAME" read from the installed FAST-UAV (its relative ../missions path breaks
# once gen_conf copies this file). tests/test_fastuav.py checks that the FAST-UAV part
# stays the installed configurations/multirotor_mdo.yaml's (the one gen_conf -p fastuav
# copies; its MTOW-requirement constraint is commented out there).
#
#   fastoad gen_conf conf.yaml -p ftsizing -s fastuav_m600_fault_tolerance.yaml
#   fastoad gen_inputs conf.yaml "$(python -c 'from ftsizing.plugin.fastuav.files import source_file; print(source_file("problem_inputs_DJI_M600.xml"))')"
#   fastoad eval conf.yaml     # or: fastoad optim conf.yaml

module_folders:

input_file: ./problem_inputs.xml
output_file: ./problem_outputs.xml

driver: om.ScipyOptimizeDriver(tol=1e-9, optimizer='SLSQP')

model:
  nonlinear_solver: om.NonlinearBlockGS(maxiter=200, atol=1.0e-9, rtol=1.0e-9, iprint=0)
  linear_solver: om.DirectSolver()
  scenarios:
    id: fastuav.scenarios.multirotor
  propulsion:
    id: fastuav.propulsion.multirotor
    gearbox: false
  geometry:
    id: fastuav.geometry.multirotor
  structures:
    id: fastuav.structures.multirotor
  wires:
    id: fastuav.propulsion.wires.multirotor
  mtow:
    id: fastuav.mtow.multirotor
  performance:
    endurance:
      id: fastuav.performance.endurance.multirotor
    missions:
      id: ftsizing.fastuav.mission
      file_path: fastuav::missions_multirotor.yaml
  # ftsizing: every single-rotor loss in hover, from FAST-UAV's arms, takeoff thrust and
  # torque, MTOW and takeoff altitude. spin_pattern: one P/N per rotor (the M600 flies
  # PNPNPN, which tolerates no single-rotor loss at any T/W: Du et al. 2015); alpha: the
  # fraction of the healthy vehicle's authority a failed one must keep (Table 5's weakest).
  fault_tolerance:
    id: ftsizing.fastuav.multirotor_fault_tolerance
    spin_pattern: PNPNPN
    alpha: 0.25
    k_cap: 3.0
    index: exact

optimization:
  design_variables:
    - name: optimization:variables:weight:mtow:k
      lower: 1.0
      upper: 40.0
    - name: optimization:variables:propulsion:multirotor:propeller:ND:k
      lower: 0.01
      upper: 1.0
    - name: optimization:variables:propulsion:multirotor:propeller:beta
      lower: 0.3
      upper: 0.6
    - name: optimization:variables:propulsion:multirotor:propeller:advance_ratio:climb
      lower: 0.01
      upper: 0.5
    - name: optimization:variables:propulsion:multirotor:propeller:advance_ratio:cruise
      lower: 0.01
      upper: 2.0
    - name: optimization:variables:propulsion:multirotor:motor:torque:k
      lower: 1.0
      upper: 20.0
    - name: optimization:variables:propulsion:multirotor:motor:speed:k
      lower: 0.1
      upper: 10.0
    - name: optimization:variables:propulsion:multirotor:battery:energy:k
      lower: 0.1
      upper: 20.0
    - name: optimization:variables:propulsion:multirotor:battery:voltage:k
      lower: 1.0
      upper: 10.0
    - name: optimization:variables:propulsion:multirotor:esc:power:k
      lower: 1.0
      upper: 15.0
    - name: optimization:variables:propulsion:multirotor:esc:voltage:k
      lower: 1.0
      upper: 15.0
    - name: optimization:variables:structures:arms:diameter:k
      lower: 0.05
      upper: 0.99
    # ftsizing: FAST-UAV's T/W input, free above the M600's 1.97 (its takeoff requirement)
    - name: mission:sizing:thrust_weight_ratio:multirotor
      lower: 1.97
      upper: 5.0
  constraints:
    - name: optimization:constraints:weight:mtow:consistency
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:propeller:airspeed:climb
      lower: 0.0
      upper: 0.01
    - name: optimization:constraints:propulsion:multirotor:propeller:airspeed:cruise
      lower: 0.0
      upper: 0.01
    - name: optimization:constraints:propulsion:multirotor:propeller:rpm:climb
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:propeller:rpm:cruise
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:motor:torque:climb
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:motor:torque:hover
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:motor:torque:cruise
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:battery:power:takeoff
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:battery:power:climb
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:battery:power:cruise
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:battery:voltage:climb
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:battery:voltage:cruise
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:esc:power:climb
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:esc:power:cruise
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:esc:voltage:min
      lower: 0.0
    - name: optimization:constraints:propulsion:multirotor:esc:voltage:max
      lower: 0.0
    - name: optimization:constraints:mission:sizing:energy:multirotor
      lower: 0.0
    # ftsizing: every sizable single-rotor loss keeps alpha rho_ref (0 when none is sizable)
    - name: data:fault_tolerance:multirotor:hover:margin_ratio:sizable_min
      lower: 0.0
  objective:
    - name: data:weight:mtow
      scaler: 0.1
