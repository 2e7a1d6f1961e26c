title: FAST-UAV fixed-wing MDO with fault tolerance (ftsizing)

# FAST-UAV's fixedwing_mdo.yaml problem (fastuav==0.2.0b0, the [fastuav] extra), run as it
# is, plus one ftsizing block at the end: no connections, no renaming. Only the mission
# system differs: ftsizing.fastuav.mission is FAST-UAV's own mission builder, its file_path
# "fastuav::NAME" read from the installed FAST-UAV. tests/test_fastuav_fixedwing.py checks
# that the FAST-UAV part stays the installed configurations/fixedwing_mdo.yaml's.
# The block: every control-surface lock at full deflection in cruise (two ailerons, a split
# elevator, the rudder; FAST-UAV sizes no control surface, their fractions are data:
# inputs with documented defaults), from FAST-UAV's wing, tails, CoG, pusher, drag polar,
# MTOW and cruise condition. One constraint is added: the worst margin ratio over the
# sizable locks, >= 0.
#
#   fastoad gen_conf conf.yaml -p ftsizing -s fastuav_fixedwing_fault_tolerance.yaml
#   fastoad gen_inputs conf.yaml "$(python -c 'from ftsizing.plugin.fastuav.files import source_file; print(source_file("problem_inputs_FW.xml"))')"
#   fastoad eval conf.yaml     # or: fastoad optim conf.yaml

module_folders: null
input_file: ./problem_inputs.xml
output_file: ./problem_outputs.xml
driver: om.ScipyOptimizeDriver(tol=1e-9, optimizer='SLSQP')
model:
  nonlinear_solver: om.NonlinearBlockGS(maxiter=200, atol=1.0e-9, rtol=1.0e-9, iprint=0)
  linear_solver: om.DirectSolver()
  scenarios:
    id: fastuav.scenarios.fixedwing
  propulsion:
    id: fastuav.propulsion.fixedwing
    gearbox: false
  geometry:
    id: fastuav.geometry.fixedwing
  structures:
    id: fastuav.structures.fixedwing
    spar_model: I_beam
  aerodynamics:
    id: fastuav.aerodynamics.fixedwing
  wires:
    id: fastuav.propulsion.wires.fixedwing
  mtow:
    id: fastuav.mtow.fixedwing
  stability:
    id: fastuav.stability.fixedwing
  performance:
    cruise_range:
      id: fastuav.performance.endurance.fixedwing
    missions:
      id: ftsizing.fastuav.mission
      file_path: fastuav::missions_fixedwing.yaml
  fault_tolerance:
    id: ftsizing.fastuav.fixedwing_fault_tolerance
    alpha: 0.25
    k_cap: 3.0
    lock_deg: 25.0
    cruise_index: xacai
optimization:
  design_variables:
  - name: optimization:variables:weight:mtow:k
    lower: 1.0
    upper: 40.0
  - name: optimization:variables:geometry:wing:loading:k
    lower: 0.1
    upper: 1.0
  - name: optimization:variables:propulsion:fixedwing:propeller:ND:k
    lower: 0.01
    upper: 1.0
  - name: optimization:variables:propulsion:fixedwing:propeller:beta
    lower: 0.48
    upper: 1.0
  - name: optimization:variables:propulsion:fixedwing:propeller:advance_ratio:climb
    lower: 0.01
    upper: 1.2
  - name: optimization:variables:propulsion:fixedwing:propeller:advance_ratio:cruise
    lower: 0.01
    upper: 1.2
  - name: optimization:variables:propulsion:fixedwing:motor:torque:k
    lower: 1.0
    upper: 20.0
  - name: optimization:variables:propulsion:fixedwing:motor:speed:k
    lower: 0.1
    upper: 10.0
  - name: optimization:variables:propulsion:fixedwing:battery:energy:k
    lower: 0.1
    upper: 20.0
  - name: optimization:variables:propulsion:fixedwing:battery:voltage:k
    lower: 1.0
    upper: 10.0
  - name: optimization:variables:propulsion:fixedwing:esc:power:k
    lower: 1.0
    upper: 15.0
  - name: optimization:variables:propulsion:fixedwing:esc:voltage:k
    lower: 1.0
    upper: 15.0
  - name: optimization:variables:geometry:wing:AR
    lower: 8.0
    upper: 20.0
  - name: optimization:variables:geometry:wing:lambda
    lower: 0.1
    upper: 1.0
  - name: optimization:variables:geometry:wing:MAC:LE:x:k
    lower: 0.01
    upper: 1.0
  - name: optimization:variables:geometry:tail:horizontal:AR
    lower: 3.0
    upper: 6.0
  - name: optimization:variables:geometry:tail:vertical:AR
    lower: 0.9
    upper: 4.0
  - name: optimization:variables:geometry:tail:horizontal:arm:k
    lower: 0.01
    upper: 1.0
  - name: optimization:variables:structures:wing:spar:depth:k
    lower: 0.01
    upper: 0.99
  - name: optimization:variables:aerodynamics:CD0:guess
    lower: 0.01
    upper: 1.0
  constraints:
  - name: optimization:constraints:weight:mtow:consistency
    lower: 0.0
  - name: optimization:constraints:weight:mtow:requirement
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:propeller:airspeed:climb
    lower: 0.0
    upper: 0.01
  - name: optimization:constraints:propulsion:fixedwing:propeller:airspeed:cruise
    lower: 0.0
    upper: 0.01
  - name: optimization:constraints:propulsion:fixedwing:propeller:rpm:climb
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:propeller:rpm:cruise
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:motor:torque:climb
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:motor:torque:cruise
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:battery:power:takeoff
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:battery:power:climb
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:battery:power:cruise
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:battery:voltage:climb
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:battery:voltage:cruise
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:esc:power:climb
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:esc:power:cruise
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:esc:voltage:min
    lower: 0.0
  - name: optimization:constraints:propulsion:fixedwing:esc:voltage:max
    lower: 0.0
  - name: optimization:constraints:geometry:fuselage:volume
    lower: 0.0
  - name: optimization:constraints:structures:wing:spar:depth
    lower: 0.0
  - name: optimization:constraints:aerodynamics:CD0:consistency
    lower: 0.0
    upper: 0.01
  - name: optimization:constraints:stability:static_margin:min
    lower: 0.0
  - name: data:fault_tolerance:fixedwing:cruise:margin_ratio:sizable_min
    lower: 0.0
  objective:
  - name: data:performance:endurance:cruise
    scaler: -0.001
