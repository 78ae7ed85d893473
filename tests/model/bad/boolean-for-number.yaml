# expect: :26:9: error: mass in load (point_mass): expected a number in SI units (kg), or a number and a unit convertible to kg (NUMBER UNIT), got 'true'
name: bad model
loading_motor:
  plugin: hill_muscle
  F_max: 20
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
  mass: true
