name: simulate_ultrastick_campaign
description: >-
  A small GUAM-style randomised campaign on the Ultra Stick 25e in cruise: 200 single
  failures in time (every type, every effector, onsets 0.5-4 s, remaining effectiveness
  30-98 %, half permanent), detected after 0.1 s, seeded; plus one aileron runaway run.
vehicle: fixed_wing_ultrastick25e
reference: {vehicle: fixed_wing_ultrastick25e}
failures:
  - rho1:lock@+25deg
simulation:
  duration_s: 10
  latency_s: 0.1
  allocator: pseudoinverse
  failures:
    - rho1:runaway@max t=1s
  campaign: {count: 200, seed: 1, onset_s: [0.5, 4.0], batch: 100}
