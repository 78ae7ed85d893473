# The Table A1 system of Cook et al. 2022 (see cook2022-table-a1.yaml) with
# the rounded latch's Coulomb friction replaced by the soft frictional latch
# of Acharya et al. 2021 (power-law friction mu F_N (F_N/N0)^n, docs/model.md
# §9.1): a 10 g load on a 3 g latch, so the contact force is the larger root
# of a nonlinear equation that ends at its fold (§9.2).  The latch is a
# plugin built out of tree: examples/soft-friction-latch.
name: Cook et al. 2022, Table A1, soft frictional latch
loading_motor: {plugin: hill_muscle, F_max: 20, v_max: 5, L_opt: 0.010, L_initial: 0.010, r_act: 200}
unlatching_motor: {plugin: linear_motor, F_max: 0.25, v_max: 1, range: 0.005}
spring: {plugin: exponential_spring, k0: 2000, l_c: 0.010, F_max: 20, mass: 2.0e-5}
latch: {plugin: soft_friction_latch, radius: 2.0e-4, mass: 0.003, mu_s: 0.05, n: -0.35, N0: 1}
load: {plugin: point_mass, mass: 0.01}
solver: {rtol: 1.0e-10, atol: 1.0e-14}
