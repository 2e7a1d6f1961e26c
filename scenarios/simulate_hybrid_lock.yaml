name: simulate_hybrid_lock
description: >-
  Hybrid FW-VTOL of the sizing paper in cruise, in closed loop: the aileron rho1 goes at
  its rate limit to +10 or +25 deg and locks there at t = 1 s (Table 4's first
  lock-in-place case, in time), the same with a VTOL-rotor loss, and a runaway to -25 deg,
  each detected after 0.1 s; LQR and the pseudoinverse allocator.
vehicle: hybrid_fw_vtol
# The static answer to the same failures (ftsizing assess), beside the dynamic one.
reference: {vehicle: hybrid_fw_vtol, exclude: [tau1, tau2, tau3, tau4]}
requirement: {k_cap: 3, alpha_min: 0.25}
failures:
  - rho1:lock@+10deg
  - rho1:lock@+25deg
  - rho1:lock@-25deg
  - rho1:lock@+25deg, tau1:loss
simulation:
  duration_s: 8
  step_s: 0.005
  latency_s: 0.1
  allocator: pseudoinverse
  failures:
    - rho1:lock@+10deg t=1s
    - rho1:lock@+25deg t=1s
    - rho1:runaway@min t=1s
    - rho1:lock@+25deg t=1s, tau1:loss t=1s
  # The paper's model gives no actuator dynamics: the Ultra Stick 25e's servos (a 30 ms
  # lag, a 20 ms delay; NASA's UltraStick25e simulation) with an assumed 300 deg/s rate
  # limit, and its motor's 0.135 s lag for every rotor.
  effector_dynamics:
    rho1: {rate_limit_per_s: 300, time_constant_s: 0.030, delay_s: 0.020}
    rho2: {rate_limit_per_s: 300, time_constant_s: 0.030, delay_s: 0.020}
    eta1: {rate_limit_per_s: 300, time_constant_s: 0.030, delay_s: 0.020}
    eta2: {rate_limit_per_s: 300, time_constant_s: 0.030, delay_s: 0.020}
    zeta: {rate_limit_per_s: 300, time_constant_s: 0.030, delay_s: 0.020}
    tau_p: {time_constant_s: 0.135, delay_s: 0.015}
    tau1: {time_constant_s: 0.135, delay_s: 0.015}
    tau2: {time_constant_s: 0.135, delay_s: 0.015}
    tau3: {time_constant_s: 0.135, delay_s: 0.015}
    tau4: {time_constant_s: 0.135, delay_s: 0.015}
  bounds: {max_attitude_deg: 30, max_recovery_s: 2}
