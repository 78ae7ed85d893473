sweep: {load.mass: {logspace: [1e-5, 1, 3]}, spring.k0: {linspace: [1000, 4000, 2]}, s: [0.5, 2]}
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: "= loading_motor.F_max * s"}
latch: {plugin: rounded_latch, radius: "= 2e-4 * (load.mass / 0.01)^(1/3)", mass: 0.003}
load: {plugin: point_mass, mass: 0.01, lever_mass: "= latch.radius * 10"}
