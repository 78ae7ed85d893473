# A spring plugin that returns NaN mid-stroke (tests/solver/plugins).
name: faulty spring
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: faulty_spring, k: 2000, fail_above: -0.001}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}
load: {plugin: point_mass, mass: 0.01}
