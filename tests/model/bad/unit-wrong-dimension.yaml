# expect: :5:10: error: F_max in loading_motor (hill_muscle): cannot convert 'mm' to N (in '20 mm'); expected a number in SI units (N), or a number and a unit convertible to N (NUMBER UNIT)
name: bad model
loading_motor:
  plugin: hill_muscle
  F_max: 20 mm
  v_max: 5
  L_opt: 0.010
  r_act: 200
unlatching_motor:
  plugin: linear_motor
  F_max: 0.25
  v_max: 1
  range: 0.005
spring:
  plugin: exponential_spring
  k0: 2000
  l_c: 0.010
  F_max: 20
  mass: 2.0e-5
latch:
  plugin: rounded_latch
  radius: 2.0e-4
  mass: 0.003
load:
  plugin: point_mass
  mass: 0.01
