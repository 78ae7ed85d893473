# Table A1 of Cook et al. 2022 (Integr. Org. Biol. 4:obac032, Appendix A),
# the values written with units as the paper prints them (g, mm, N/mm):
# the same system as table-a1.yaml, converted to SI on loading.
name: Cook et al. 2022, Table A1, with units
loading_motor: {plugin: hill_muscle, F_max: 20 N, v_max: 5 m/s, L_opt: 10 mm, L_initial: 10 mm, r_act: 200 1/s}
unlatching_motor: {plugin: linear_motor, F_max: 250 mN, v_max: 1000 mm/s, range: 5 mm}
spring: {plugin: exponential_spring, k0: 2 N/mm, l_c: 10 mm, F_max: 20 N, mass: 0.02 g}
latch: {plugin: rounded_latch, radius: 0.2 mm, mass: 3 g}
load: {plugin: point_mass, mass: 10 g}
solver: {rtol: 1.0e-10, atol: 1.0e-14}
