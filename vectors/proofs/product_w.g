# product_w.g -- Hamilton product (eq. 5), scalar component w.
#
## check: (W - ex) * 1b53 <= 4.03125
#
# Budget in vectors/README.md "product": 4u, |c_i - x_i| <= 4u |a||b|.
# Proved here (Results line, in units of u): |W - w| <= 4.0196 u |a||b|.
# This does NOT imply the 4u budget: it is 4u to first order only. In the
# model used (standard model with free d's) 4u is false: t1 = 1 (a = b = e_1),
# d1 = e1 = e2 = dW = u gives an error of (1 + u)^4 - 1 = 4u + 6u^2 + ... . Real
# binary64 rounding never reaches that (a sum with 0 is exact), and 4u is the
# Jeannerod-Rump bound for a 4-term inner product, but that argument is not
# checked here. The check line above is therefore 4u + u/32, not 4u.
#
# Evaluation order (algebra.hpp `hamilton`, linalg.hpp `dot`; double, no FMA):
#     w = a0*b0 - ((a1*b1 + a2*b2) + a3*b3)
#
# Model, normalisation, parametrisation and proof method: as in product_vec.g
# (standard model from fp_model.g, no underflow/overflow of a product, WLOG
# |a||b| = 1 by homogeneity, sum |a_i b_i| <= |a||b| by Cauchy-Schwarz, the
# cross-polytope parametrised by a box; hand steps: homogeneity, Cauchy-Schwarz).
# The nesting order puts the terms with the fewest roundings outside
# (t0: 2 roundings, t3: 3, t1 and t2: 4), which keeps the dichotomy slack small.
#@ -Eprecision=256
#@ -Echange-threshold=0

t0 = s0 * l0;
t3 = s3 * (1 - l0) * l1;
t1 = s1 * (1 - l0) * (1 - l1) * l2;
t2 = s2 * (1 - l0) * (1 - l1) * (1 - l2);
P0 = t0 * (1 + d0);
P1 = t1 * (1 + d1);
P2 = t2 * (1 + d2);
P3 = t3 * (1 + d3);
D = ((P1 + P2) * (1 + e1) + P3) * (1 + e2);   # dot(va, vb)
W = (P0 - D) * (1 + dW);
ex = t0 - t1 - t2 - t3;

g0 = (1 + d0) * (1 + dW) - 1;
g1 = (1 + d1) * (1 + e1) * (1 + e2) * (1 + dW) - 1;
g2 = (1 + d2) * (1 + e1) * (1 + e2) * (1 + dW) - 1;
g3 = (1 + d3) * (1 + e2) * (1 + dW) - 1;
I2 = s1 * l2 * g1 + (1 - l2) * s2 * g2;
I1 = s3 * l1 * g3 + (1 - l1) * I2;
E  = s0 * l0 * g0 - (1 - l0) * I1;

{ s0 in [-1,1] /\ s1 in [-1,1] /\ s2 in [-1,1] /\ s3 in [-1,1]
  /\ l0 in [0,1] /\ l1 in [0,1] /\ l2 in [0,1]
  /\ |d0| <= 1b-53 /\ |d1| <= 1b-53 /\ |d2| <= 1b-53 /\ |d3| <= 1b-53
  /\ |e1| <= 1b-53 /\ |e2| <= 1b-53 /\ |dW| <= 1b-53
  -> (W - ex) * 1b53 in ? }

W - ex -> E;
|I2| <= 513b-60 $ l2;          # (4 + 1/128) u
|I1| <= 514b-60 $ l1;
|E| <= 515b-60 $ l0;
