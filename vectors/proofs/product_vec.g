# product_vec.g -- Hamilton product (eq. 5), vector components x, y, z.
#
## check: (X - ex) * 1b53 <= 4.03125
#
# Budget checked: vectors/README.md "product", 4u: |c_i - x_i| <= 4u |a||b|.
# Proved here (Results line, in units of u): |X - x| <= 3.0235 u |a||b|,
# which implies the budget.
#
# Evaluation order (reference/include/quatref/reference/algebra.hpp `hamilton`,
# linalg.hpp `operator+`, `operator*`, `cross`; double, no FMA):
#     x = (a0*b1 + b0*a1) + (a2*b3 - a3*b2)
#     y = (a0*b2 + b0*a2) + (a3*b1 - a1*b3)
#     z = (a0*b3 + b0*a3) + (a1*b2 - a2*b1)
# i.e. every vector component is  (p0 + p1) + (p2 - p3)  with four exact products
# p_k = a_i b_j in which every a_i and every b_j occurs once.
#
# Model (fp_model.g): every rounding is  exact * (1 + d), |d| <= u; no product
# underflows or overflows. Normalisation: the computed value is then homogeneous
# of degree 1 in the p_k (for fixed d's), so WLOG S = |a||b| = 1 -- the bound is
# a statement about  (X - x) / (|a||b|). By Cauchy-Schwarz (the pairs (i, j) form
# a permutation) sum |p_k| <= |a||b| = 1, so t_k = p_k lies in the cross-polytope
# sum |t_k| <= 1, which is parametrised exactly by the box
#     t0 = s0 l0, t1 = s1 (1-l0) l1, t2 = s2 (1-l0)(1-l1) l2,
#     t3 = s3 (1-l0)(1-l1)(1-l2),     s_k in [-1,1], l_k in [0,1]
# (every point of the cross-polytope is reached). Hand steps, not checked by
# Gappa: the homogeneity argument and Cauchy-Schwarz.
#
# Proof: the rewriting hint  X - ex -> E  is an identity (Gappa checks it by field
# normalisation; the test fails on any warning); E is the error in the nested
# ("Horner") form  l0 A + (1 - l0) B  whose levels are bounded one after the other
# by dichotomy on l2, then l1, then l0 (each level is a convex combination, which
# interval arithmetic only sees on small sub-ranges of l_k).
#@ -Eprecision=256
#@ -Echange-threshold=0

t0 = s0 * l0;
t1 = s1 * (1 - l0) * l1;
t2 = s2 * (1 - l0) * (1 - l1) * l2;
t3 = s3 * (1 - l0) * (1 - l1) * (1 - l2);
P0 = t0 * (1 + d0);            # fl(a_i b_j)
P1 = t1 * (1 + d1);
P2 = t2 * (1 + d2);
P3 = t3 * (1 + d3);
A = (P0 + P1) * (1 + dA);      # a0 vb + b0 va
B = (P2 - P3) * (1 + dB);      # cross product component
X = (A + B) * (1 + dX);        # the sum
ex = t0 + t1 + t2 - t3;        # exact component

g0 = (1 + d0) * (1 + dA) * (1 + dX) - 1;
g1 = (1 + d1) * (1 + dA) * (1 + dX) - 1;
g2 = (1 + d2) * (1 + dB) * (1 + dX) - 1;
g3 = (1 + d3) * (1 + dB) * (1 + dX) - 1;
I2 = s2 * l2 * g2 - (1 - l2) * s3 * g3;
I1 = s1 * l1 * g1 + (1 - l1) * I2;
E  = s0 * l0 * g0 + (1 - l0) * I1;

{ s0 in [-1,1] /\ s1 in [-1,1] /\ s2 in [-1,1] /\ s3 in [-1,1]
  /\ l0 in [0,1] /\ l1 in [0,1] /\ l2 in [0,1]
  /\ |d0| <= 1b-53 /\ |d1| <= 1b-53 /\ |d2| <= 1b-53 /\ |d3| <= 1b-53
  /\ |dA| <= 1b-53 /\ |dB| <= 1b-53 /\ |dX| <= 1b-53
  -> (X - ex) * 1b53 in ? }

X - ex -> E;
|I2| <= 385b-60 $ l2;          # (3 + 1/128) u
|I1| <= 386b-60 $ l1;          # (3 + 2/128) u
|E| <= 387b-60 $ l0;           # (3 + 3/128) u
