# The finger snap of Acharya, Challita, Ilton & Bhamla 2021 (J. R. Soc.
# Interface 18:20210672) as their model code sets it up (docs/model.md
# §9.6): a linear spring loaded by a constant 70 N against a soft frictional
# latch (power-law friction mu F_N (F_N/N0)^n of the finger pads), released
# by a 100 N motor.  The contact starts at theta0 = 1 degree on the latch's
# curve (runway = -R sin 1 deg).  Friction aids loading (the latch holds
# more as mu grows) and hinders release: v_to peaks where the motor takes
# over from the latch, at mu* = tan 1 deg (70 cos 1 deg)^0.35 = 0.0772116.
# The latch is a plugin built out of tree: examples/soft-friction-latch.
name: Acharya et al. 2021, finger snap
loading_motor: {plugin: linear_motor, F_max: 70, v_max: .inf, range: 1}
unlatching_motor: {plugin: linear_motor, F_max: 100, v_max: 0.05, range: 0.1}
spring: {plugin: linear_spring, k: 2000, mass: 0}
latch: {plugin: soft_friction_latch, radius: 0.1, mass: 1, mu_s: 0.0772116, n: -0.35, N0: 1,
        runway: -0.0017452406437283513}
load: {plugin: point_mass, mass: 1}
solver: {rtol: 1.0e-10, atol: 1.0e-14}
# mu_s = mu_k (mu_k defaults to mu_s) from 0 to 1.
sweep:
  latch.mu_s: {linspace: [0, 1, 401]}
