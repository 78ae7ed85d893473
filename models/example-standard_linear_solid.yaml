# Example: the Table A1 system of Cook et al. 2022 (cook2022-table-a1.yaml)
# with a viscoelastic spring (standard_linear_solid).  Loading is
# quasi-static, so the muscle (20 N, range 3 mm) loads the relaxed
# stiffness k_inf = 2000 N/m to |y0| ≈ 2 mm, storing ≈ 4 mJ as in Table A1.
# On release the spring is stiffer at first (k_0 = 4000 N/m, so
# k2 = k_inf k_0/(k_0 - k_inf) = 4000 N/m) and its dashpot (eta = 8 N s/m,
# relaxation time eta/(k_0 + k2) = 1 ms, about the release time) dissipates
# part of the stored energy: v_to is below the linear spring's.
# SI units throughout.
name: Table A1 with a standard linear solid spring
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, L_initial: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: standard_linear_solid, k_0: 4000, k_inf: 2000, eta: 8, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}
load: {plugin: point_mass, mass: 0.01}
solver: {rtol: 1.0e-10, atol: 1.0e-14}
