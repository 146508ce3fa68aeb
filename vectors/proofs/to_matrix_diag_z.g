# to_matrix_diag_z.g -- active rotation matrix, diagonal entry R[2][2].
#
## check: (R - exact) * 1b53 <= 12
#
# Budget checked: vectors/README.md "to_matrix", 13u per entry for any non-zero
# q. Proved here (Results line, in units of u): |R - exact| <= 11.05 u, which
# implies the budget.
#
# Evaluation order (reference/include/quatref/reference/rotation.hpp
# `active_matrix`, algebra.hpp `squared_norm`, linalg.hpp; double, no FMA):
#     D  = w*w - ((x*x + y*y) + z*z)              (q.w*q.w - dot(v, v))
#     r  = D + 2*(z*z)                             (D*1 + (2w)*0 are exact)
#     n2 = ((w*w + x*x) + y*y) + z*z               (squared_norm)
#     R  = (1/n2) * r
# Each square is one rounded product used everywhere it occurs (the same
# double operation gives the same double), so each has one d: pw, px, py, pz.
# Exact entry: (w^2 + z^2 - x^2 - y^2) / |q|^2.
#
# Model: standard model of fp_model.g (no product/quotient underflows, nothing
# overflows). For fixed d's the computed entry is invariant under q -> c q (every
# intermediate is homogeneous), so WLOG |q| = 1, and the squares
# (a_w, a_x, a_y, a_z) = (w^2, x^2, y^2, z^2) lie on the unit simplex,
# parametrised exactly by the box l0, l1, l2 in [0, 1]:
#     a_w = l0, a_z = (1-l0) l1, a_x = (1-l0)(1-l1) l2, a_y = (1-l0)(1-l1)(1-l2).
# Hand step, not checked by Gappa: the homogeneity argument.
#
# Proof: with rho = r - exact and mu = n2 - 1 (both linear in the squares),
#     R - exact = ((1+h)(1+k) rho + exact ((1+h)(1+k) - 1 - mu)) / (1 + mu)
# (an identity, checked by Gappa's field normalisation); rho and mu are rewritten
# to nested convex combinations of their per-square coefficients (identities,
# also checked) and bounded level by level by dichotomy; |exact| <= 1 follows
# from exact = 1 - 2 (1-l0)(1-l1). The decorrelation of rho, mu and exact costs
# a little (first order: 5 + 4 + 2 = 11u).
#@ -Eprecision=256
#@ -Echange-threshold=0

ax = (1 - l0) * (1 - l1) * l2;
ay = (1 - l0) * (1 - l1) * (1 - l2);
az = (1 - l0) * l1;

cw = (1 + pw) * (1 + f3) * (1 + f4) - 1;
cx = 1 - (1 + px) * (1 + f1) * (1 + f2) * (1 + f3) * (1 + f4);
cy = 1 - (1 + py) * (1 + f1) * (1 + f2) * (1 + f3) * (1 + f4);
cz = (1 + pz) * (2 - (1 + f2) * (1 + f3)) * (1 + f4) - 1;

mw = (1 + pw) * (1 + g1) * (1 + g2) * (1 + g3) - 1;
mx = (1 + px) * (1 + g1) * (1 + g2) * (1 + g3) - 1;
my = (1 + py) * (1 + g2) * (1 + g3) - 1;
mz = (1 + pz) * (1 + g3) - 1;

rho2 = l2 * cx + (1 - l2) * cy;
rho1 = l1 * cz + (1 - l1) * rho2;
rho0 = l0 * cw + (1 - l0) * rho1;
mu2 = l2 * mx + (1 - l2) * my;
mu1 = l1 * mz + (1 - l1) * mu2;
mu0 = l0 * mw + (1 - l0) * mu1;
exact = l0 + az - ax - ay;
WW = l0 * (1 + pw);
XX = ax * (1 + px);
YY = ay * (1 + py);
ZZ = az * (1 + pz);
s1 = (XX + YY) * (1 + f1);
s2 = (s1 + ZZ) * (1 + f2);
D  = (WW - s2) * (1 + f3);
r  = (D + 2 * ZZ) * (1 + f4);
m1 = (WW + XX) * (1 + g1);
m2 = (m1 + YY) * (1 + g2);
m3 = (m2 + ZZ) * (1 + g3);
inv = (1 / m3) * (1 + h);
R  = inv * r * (1 + k);

{ l0 in [0,1] /\ l1 in [0,1] /\ l2 in [0,1]
  /\ |pw| <= 1b-53 /\ |px| <= 1b-53 /\ |py| <= 1b-53 /\ |pz| <= 1b-53
  /\ |f1| <= 1b-53 /\ |f2| <= 1b-53 /\ |f3| <= 1b-53 /\ |f4| <= 1b-53
  /\ |g1| <= 1b-53 /\ |g2| <= 1b-53 /\ |g3| <= 1b-53
  /\ |h| <= 1b-53 /\ |k| <= 1b-53
  -> (R - exact) * 1b53 in ? }

R - exact -> ((1 + h) * (1 + k) * (r - exact) + exact * ((1 + h) * (1 + k) - 1 - (m3 - 1))) / (1 + (m3 - 1)) { m3 <> 0 };
r - exact -> rho0;
m3 - 1 -> mu0;
exact -> 1 - 2 * (1 - l0) * (1 - l1);
|rho2| <= 641b-60 $ l2;
|rho1| <= 642b-60 $ l1;
|rho0| <= 643b-60 $ l0;
|mu2| <= 513b-60 $ l2;
|mu1| <= 514b-60 $ l1;
|mu0| <= 515b-60 $ l0;

