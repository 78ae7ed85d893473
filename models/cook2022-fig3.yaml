# Fig. 3 of Cook et al. 2022: maximum power against load mass, LaMSA and
# direct actuation by the loading motor with force-velocity and activation
# dynamics (v_max 5 m/s, r_act 200/s), activation only (v_max = inf) and
# force-velocity only (r_act = inf) — plus neither (both inf), which the
# grid includes.  Table A1 system otherwise (cook2022-table-a1.yaml);
# load mass 1e-5 ... 1 kg, 8 points per decade.  LaMSA does not depend on
# the loading motor's dynamics (quasi-static loading).
#   lamsa sweep models/cook2022-fig3.yaml -o fig3.csv
#   lamsa plot fig3.csv --x 'load.mass [kg]' --metric P_max
name: Cook et al. 2022, Fig. 3
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, L_initial: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}
load: {plugin: point_mass, mass: 0.01}
solver: {rtol: 1.0e-10, atol: 1.0e-14}
sweep:
  loading_motor.v_max: [5, .inf]
  loading_motor.r_act: [200, .inf]
  load.mass: {logspace: [1.0e-5, 1.0, 41]}
