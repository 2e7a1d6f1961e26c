title: FAST-UAV hybrid VTOL MDO with fault tolerance (ftsizing)

# FAST-UAV's hybrid_mdo.yaml problem (fastuav==0.2.0b0, the [fastuav] extra), run as it
# is, plus one ftsizing block: no connections, no renaming. Only the mission system
# differs: ftsizing.fastuav.mission is FAST-UAV's own mission builder, its file_path
# "fastuav::NAME" read from the installed FAST-UAV. tests/test_fastuav_hybrid.py checks
# that the FAST-UAV part stays the installed configurations/hybrid_mdo.yaml's.
# A second small system, control_surfaces (before mtow), writes FAST-UAV's
# data:weight:misc:mass (its input for non-modelled parts): the control surfaces' servos
# and hinges plus data:fault_tolerance:hybrid:misc:mass:other.
#
#   fastoad gen_conf conf.yaml -p ftsizing -s fastuav_hybrid_fault_tolerance.yaml
#   fastoad gen_inputs conf.yaml "$(python -c 'from ftsizing.plugin.fastuav.files import source_file; print(source_file("problem_inputs_hybrid.xml"))')"
#   fastoad eval conf.yaml     # or: fastoad optim conf.yaml

module_folders:

input_file: ./problem_inputs.xml
output_file: ./problem_outputs.xml

driver: om.ScipyOptimizeDriver(tol=1e-9, optimizer='SLSQP')

model:
  nonlinear_solver: om.NonlinearBlockGS(maxiter=300, atol=1.0e-9, rtol=1.0e-9, iprint=0)
  linear_solver: om.DirectSolver()
  scenarios:
    id: fastuav.scenarios.hybrid
  propulsion:
    id: fastuav.propulsion.hybrid
    gearbox: false
  geometry:
    id: fastuav.geometry.hybrid
  structures:
    id: fastuav.structures.hybrid
    spar_model: I_beam
  aerodynamics:
    id: fastuav.aerodynamics.hybrid
  wires:
    id: fastuav.propulsion.wires.hybrid
  # ftsizing: the control surfaces FAST-UAV does not size (ailerons, split elevator, rudder;
  # area fractions are data: inputs with documented defaults), their servos and hinges
  # written into FAST-UAV's data:weight:misc:mass, before FAST-UAV's MTOW sums it.
  control_surfaces:
    id: ftsizing.fastuav.control_surfaces
  mtow:
    id: fastuav.mtow.hybrid
  stability:
    id: fastuav.stability.hybrid
  performance:
    cruise_range:
      id: fastuav.performance.endurance.hybrid
    missions:
      id: ftsizing.fastuav.mission
      file_path: fastuav::missions_hybrid.yaml
  # ftsizing: every lift-rotor loss in hover and every control-surface lock at full
  # deflection in cruise, from FAST-UAV's wing, tails, lift-rotor positions, thrusts,
  # torques, drag polar, MTOW, CoG and cruise condition. spin_pattern: one P/N per lift
  # rotor, front-right, rear-right, rear-left, front-left (NPNP: diagonal pairs; FAST-UAV
  # has no spins). A quad tolerates no lift-rotor loss at any T/W; with FAST-UAV's coaxial
  # arms (is_coaxial 1, 8 propellers) give 8 letters, e.g. NPPNNPPN.
  fault_tolerance:
    id: ftsizing.fastuav.hybrid_fault_tolerance
    spin_pattern: NPNP
    alpha: 0.25
    k_cap: 3.0
    lock_deg: 25.0
    index: exact
    cruise_index: xacai

optimization:
  design_variables:
  - name: optimization:variables:weight:mtow:k
    lower: 1.0
    upper: 40.0
  - name: optimization:variables:geometry:projected_area:top:k
    lower: 1.0
    upper: 5.0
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
  - name: optimization:variables:propulsion:multirotor:propeller:ND:k
    lower: 0.01
    upper: 1.0
  - name: optimization:variables:propulsion:multirotor:propeller:beta
    lower: 0.3
    upper: 0.6
  - name: optimization:variables:propulsion:multirotor:propeller:advance_ratio:climb
    lower: 0.01
    upper: 0.5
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
  - name: optimization:variables:structures:wing:spar:web:depth:k
    lower: 1.0
    upper: 5.0
  - name: optimization:variables:structures:arms:diameter:k
    lower: 0.05
    upper: 0.99
  - name: optimization:variables:aerodynamics:CD0:guess
    lower: 0.01
    upper: 1.0
  # ftsizing: FAST-UAV's lift T/W input, free above its 1.3 (its takeoff requirement)
  - name: mission:sizing:thrust_weight_ratio:multirotor
    lower: 1.3
    upper: 3.0
  constraints:
  - name: optimization:constraints:weight:mtow:consistency
    lower: 0.0
  - name: optimization:constraints:weight:mtow:requirement
    lower: 0.0
  - name: optimization:constraints:geometry:projected_area:top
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
  - name: optimization:constraints:propulsion:multirotor:propeller:airspeed:climb
    lower: 0.0
    upper: 0.01
  - name: optimization:constraints:propulsion:multirotor:propeller:rpm:climb
    lower: 0.0
  - name: optimization:constraints:propulsion:multirotor:motor:torque:climb
    lower: 0.0
  - name: optimization:constraints:propulsion:multirotor:motor:torque:hover
    lower: 0.0
  - name: optimization:constraints:propulsion:multirotor:battery:power:takeoff
    lower: 0.0
  - name: optimization:constraints:propulsion:multirotor:battery:power:climb
    lower: 0.0
  - name: optimization:constraints:propulsion:multirotor:battery:voltage:climb
    lower: 0.0
  - name: optimization:constraints:propulsion:multirotor:esc:power:climb
    lower: 0.0
  - name: optimization:constraints:propulsion:multirotor:esc:voltage:min
    lower: 0.0
  - name: optimization:constraints:propulsion:multirotor:esc:voltage:max
    lower: 0.0
  - name: optimization:constraints:geometry:fuselage:volume
    lower: 0.0
  - name: optimization:constraints:geometry:multirotor:propeller:y
    lower: 0.0
  - name: optimization:constraints:structures:wing:spar:depth
    lower: 0.0
  - name: optimization:constraints:structures:wing:spar:stress:VTOL
    lower: 0.0
  - name: optimization:constraints:aerodynamics:CD0:consistency
    lower: 0.0
    upper: 0.01
  - name: optimization:constraints:stability:static_margin:min
    lower: 0.0
  # ftsizing: the lift T/W covers what every sizable lift-rotor loss needs (0 when none is
  # sizable), and every sizable surface lock keeps alpha rho_ref. Together they are
  # margin_ratio:sizable_min >= 0, in a form SLSQP can follow from an infeasible start (the
  # margin ratio of a rotor loss is flat where the healthy vehicle cannot hover yet).
  - name: data:fault_tolerance:hybrid:hover:thrust_weight_ratio:margin
    lower: 0.0
  - name: data:fault_tolerance:hybrid:cruise:margin_ratio:sizable_min
    lower: 0.0
  objective:
  - name: data:performance:endurance:cruise
    scaler: -0.001
