# The Table A1 system in block style, without a name (so the model is
# named after the file) and without a solver section (all defaults).
loading_motor:
  plugin: hill_muscle
  F_max: 20        # N
  v_max: 5         # m/s
  L_opt: 0.010     # m
  r_act: 200       # 1/s
unlatching_motor:
  plugin: linear_motor
  F_max: 0.25
  v_max: 1
  range: 0.005
  braking: true
spring:
  plugin: exponential_spring
  k0: 2000
  l_c: 0.010
  mass: 2.0e-5
latch:
  plugin: rounded_latch
  radius: 2.0e-4
  mass: 0.003
  mu: 0.05
load:
  plugin: point_mass
  mass: 0.01
  EMA: 0.5
