# Chained expressions without a sweep, written in the reverse of their
# evaluation order: latch.radius uses load.mass, which uses spring.k0,
# which uses loading_motor.F_max.  The values are Table A1's.
latch:
  plugin: rounded_latch
  radius: = 2e-4 * (load.mass / 0.01)^(1/3)   # plain scalars work too
  mass: 0.003
load: {plugin: point_mass, mass: "= spring.k0 / 2e5"}
spring: {plugin: exponential_spring, k0: "= 100 * loading_motor.F_max", l_c: 0.010, F_max: 20, mass: 2.0e-5}
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
