# Example: the Table A1 system of Cook et al. 2022 (cook2022-table-a1.yaml)
# with its spring given as a bar of exponentially stiffening material
# (exponential_elastic_extensional): initial modulus E = 2 MPa, a 10 mm²
# cross-section, 10 mm long, density 1300 kg/m³, failure stress 2 MPa,
# l_c = 10 mm.  The mapping k0 = E A / L = 2000 N/m, F_max = sigma_f A =
# 20 N gives exactly the Table A1 spring, but with the bar's own mass
# rho A L = 0.13 g instead of 20 mg; the muscle loads it to |y0| ≈ 2 mm,
# storing ≈ 4.3 mJ.  SI units throughout.
name: Table A1 with an exponential elastic bar
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, L_initial: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_elastic_extensional, E: 2.0e6, A: 1.0e-5, L: 0.010, rho: 1300, sigma_f: 2.0e6, l_c: 0.010}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}
load: {plugin: point_mass, mass: 0.01}
solver: {rtol: 1.0e-10, atol: 1.0e-14}
