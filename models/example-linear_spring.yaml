# Example: the Table A1 system of Cook et al. 2022 (cook2022-table-a1.yaml)
# with its exponential spring swapped for a linear_spring.  k = 2000 N/m is
# the exponential spring's stiffness at rest; the Hill muscle (20 N, range
# 3 mm) loads it to |y0| ≈ 2 mm, storing E_spring = ½ k y0² ≈ 4 mJ, about
# the Table A1 energy.  F_max = 20 N (range F_max/k = 10 mm) is never
# reached.  SI units throughout.
name: Table A1 with a linear spring
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, L_initial: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: linear_spring, k: 2000, F_max: 20, mass: 2.0e-5}
latch: {plugin: rounded_latch, radius: 2.0e-4, mass: 0.003}
load: {plugin: point_mass, mass: 0.01}
solver: {rtol: 1.0e-10, atol: 1.0e-14}
