# expect: :5:42: error: k0 in spring (exponential_spring): the expressions depend on each other in a cycle: spring.k0 -> latch.radius -> load.mass -> spring.k0
name: three expressions in a cycle
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: "= 1e7 * latch.radius", l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: "= 2e-4 * (load.mass / 0.01)^(1/3)", mass: 0.003}
load: {plugin: point_mass, mass: "= spring.k0 / 2e5"}
