# Example: the Table A1 system of Cook et al. 2022 (cook2022-table-a1.yaml)
# with its rounded latch swapped for a parabolic_latch.  The coefficient
# c = 1/(2R) = 2500 1/m matches the rounded latch (R = 0.2 mm) near its
# start, y_L ≈ u²/(2R), but the parabola never turns vertical: the latch
# travels further (≈ 0.2 mm) before the load loses contact, so unlatching
# takes longer than with the rounded latch.  The width w = 0.3 mm (edge
# height c w² = 0.225 mm, edge slope 2 c w = 1.5) leaves the edge unreached.
# The spring (exponential, Table A1) stores ≈ 4.3 mJ.  SI units throughout.
name: Table A1 with a parabolic latch
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, L_initial: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: parabolic_latch, coefficient: 2500, width: 3.0e-4, mass: 0.003}
load: {plugin: point_mass, mass: 0.01}
solver: {rtol: 1.0e-10, atol: 1.0e-14}
