# to_matrix_offdiag.g -- active rotation matrix, the six off-diagonal entries.
#
## check: (R - exact) * 1b53 <= 12
#
# Budget checked: vectors/README.md "to_matrix", 13u per entry for any non-zero
# q. Proved here (Results line, in units of u): |R - exact| <= 8.04 u, which
# implies the budget.
#
# Evaluation order (rotation.hpp `active_matrix`, linalg.hpp; double, no FMA).
# Entry (i, j), i != j, with k the third index and sigma = +-1:
#     r = (D*0 + (2w)*(sigma v_k)) + 2*(v_i*v_j) = 2 * fl(sigma fl(w v_k) + fl(v_i v_j))
# (D*0 and the addition of that zero are exact, 2w is exact, (2w)*(sigma v_k) =
# 2 sigma fl(w v_k) exactly, and a sum of doubled doubles is the doubled sum), then
#     R = (1/n2) * r,   n2 = ((w*w + x*x) + y*y) + z*z.
# Exact entry: 2 (v_i v_j + sigma w v_k) / |q|^2. One script covers all six
# entries: the signs are absorbed into sP, sQ in [-1, 1].
#
# Model: standard model of fp_model.g (no product/quotient underflows, nothing
# overflows); WLOG |q| = 1 by homogeneity (as in to_matrix_diag_x.g). Then
# P = 2 v_i v_j, Q = 2 sigma w v_k satisfy |P| + |Q| <= (v_i^2 + v_j^2) + (w^2 + v_k^2)
# = 1, parametrised exactly by P = sP l, Q = sQ (1 - l). The squares of n2 are
# given their own simplex parameters l0, l1, l2 and own d's (pw..pz), i.e. n2 is
# decoupled from P and Q -- a sound over-approximation. Hand steps, not checked
# by Gappa: homogeneity, |P| + |Q| <= 1 (2|ab| <= a^2 + b^2).
#
# Proof: as in to_matrix_diag_x.g (identity for R - exact, rho and mu in nested
# form bounded by dichotomy, |exact| <= 1 by dichotomy on l). First order:
# 2u (rho) + 4u (mu) + 2u (h, k) = 8u.
#@ -Eprecision=256
#@ -Echange-threshold=0

P = sP * l;
Q = sQ * (1 - l);
r = (P * (1 + p1) - Q * (1 + p2)) * (1 + f);
exact = P - Q;
c1 = (1 + p1) * (1 + f) - 1;
c2 = (1 + p2) * (1 + f) - 1;
rhoO = sP * l * c1 - (1 - l) * sQ * c2;

ax = (1 - l0) * l1;
ay = (1 - l0) * (1 - l1) * l2;
az = (1 - l0) * (1 - l1) * (1 - l2);
WW = l0 * (1 + pw);
XX = ax * (1 + px);
YY = ay * (1 + py);
ZZ = az * (1 + pz);
m1 = (WW + XX) * (1 + g1);
m2 = (m1 + YY) * (1 + g2);
m3 = (m2 + ZZ) * (1 + g3);
mw = (1 + pw) * (1 + g1) * (1 + g2) * (1 + g3) - 1;
mx = (1 + px) * (1 + g1) * (1 + g2) * (1 + g3) - 1;
my = (1 + py) * (1 + g2) * (1 + g3) - 1;
mz = (1 + pz) * (1 + g3) - 1;
mu2 = l2 * my + (1 - l2) * mz;
mu1 = l1 * mx + (1 - l1) * mu2;
mu0 = l0 * mw + (1 - l0) * mu1;
inv = (1 / m3) * (1 + h);
R  = inv * r * (1 + k);

{ l in [0,1] /\ sP in [-1,1] /\ sQ in [-1,1]
  /\ l0 in [0,1] /\ l1 in [0,1] /\ l2 in [0,1]
  /\ |p1| <= 1b-53 /\ |p2| <= 1b-53 /\ |f| <= 1b-53
  /\ |pw| <= 1b-53 /\ |px| <= 1b-53 /\ |py| <= 1b-53 /\ |pz| <= 1b-53
  /\ |g1| <= 1b-53 /\ |g2| <= 1b-53 /\ |g3| <= 1b-53
  /\ |h| <= 1b-53 /\ |k| <= 1b-53
  -> (R - exact) * 1b53 in ? }

R - exact -> ((1 + h) * (1 + k) * (r - exact) + exact * ((1 + h) * (1 + k) - 1 - (m3 - 1))) / (1 + (m3 - 1)) { m3 <> 0 };
r - exact -> rhoO;
m3 - 1 -> mu0;
|rhoO| <= 257b-60 $ l;
|exact| <= 1025b-10 $ l;
|mu2| <= 385b-60 $ l2;
|mu1| <= 514b-60 $ l1;
|mu0| <= 515b-60 $ l0;
