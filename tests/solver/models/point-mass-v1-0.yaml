# Table A1 (models/cook2022-table-a1.yaml) with its load replaced by a
# plugin built against ABI 1.0 (tests/solver/plugins/point_mass_v1_0.c).
name: Table A1 with a load plugin built against ABI 1.0
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, L_initial: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}
load: {plugin: point_mass_v1_0, mass: 0.01}
solver: {rtol: 1.0e-10, atol: 1.0e-14}
