# A sweep over four axes: a logspace, a linspace, an explicit list and a
# free variable that only expressions use (docs/model-format.md, section 9).
name: sweep example
sweep:
  load.mass: {logspace: [1.0e-5, 1.0, 25]}   # 25 points, log-spaced
  spring.k0: {linspace: [1000, 4000, 7]}     # 1000, 1500, ..., 4000
  loading_motor.r_act: [200, .inf]
  s: {linspace: [0.5, 2, 4]}                 # a free variable
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: "= 2e-4 * (load.mass / 0.01)^(1/3)", mass: "= 0.003 * s"}
load: {plugin: point_mass, mass: 0.01}
