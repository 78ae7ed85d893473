# expect: :6:47: error: radius in latch (rounded_latch): invalid expression '0.2 mm * (load.mass / 0.01)^(1/3)': expected an operator (+ - * / ^) at 'mm * (load.mass / 0.01)^(1/3)' (a product is written with '*'; an expression takes no units: it computes in SI units)
name: a unit inside an expression
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: "= 0.2 mm * (load.mass / 0.01)^(1/3)", mass: 0.003}
load: {plugin: point_mass, mass: 0.01}
