# expect: :11:3: error: the sweep has too many points: 1000000 x 1000000 x 10000 is more than 9007199254740992 (2^53)
name: a sweep of more than 2^53 points
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}
load: {plugin: point_mass, mass: 0.01}
sweep:
  spring.k0: {linspace: [1000, 4000, 1000000]}
  load.mass: {logspace: [1e-5, 1, 1000000]}
  loading_motor.F_max: {linspace: [10, 30, 10000]}
