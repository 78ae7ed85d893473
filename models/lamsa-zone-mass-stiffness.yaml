# A "LaMSA zone" map (Cook et al. 2022, Fig. 4 style): where LaMSA beats the
# same muscle driving the load directly, over load mass and spring
# stiffness, for the Table A1 system.  The ratio columns of the sweep
# (ratio.P_max, ...) are LaMSA / direct; > 1 is the LaMSA zone.
#   lamsa sweep models/lamsa-zone-mass-stiffness.yaml -o zone.csv
#   lamsa plot zone.csv --zone --metric P_max
name: LaMSA zone over load mass and spring stiffness
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, L_initial: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}
load: {plugin: point_mass, mass: 0.01}
sweep:
  spring.k0: {logspace: [200, 20000, 21]}
  load.mass: {logspace: [1.0e-5, 1.0, 26]}
