# .inf in every spelling YAML 1.1 / 1.2 allows, where the plugin allows it.
name: infinities
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: .inf, L_opt: 0.010, r_act: .Inf}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: +.inf, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: .INF}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003, max_latching_dist: +.Inf}
load: {plugin: point_mass, mass: 0.01}
solver: {max_steps: 5000, samples: 2}
