# rotate.g -- rotate(q, v) = vec(q (.) [0, v] (.) inverse(q)): the composition.
#
## check: ei * 1b53 <= 5.03125
## check: total * 1b53 <= 15
## assumes: product_w.g <= 4.03125
## assumes: product_vec.g <= 3.03125
#
# Budget checked: vectors/README.md "rotate", 17u |v| per component.
# Proved (Results lines, in units of u): the inverse's per-component relative
# error ei is at most 5.0235 u, and the composed bound `total` at most 14.68 u,
# which implies the budget -- given the step lemmas below (a chain, not one
# end-to-end Gappa proof).
#
# Evaluation order (rotation.hpp `rotate`, algebra.hpp `hamilton`, `inverse`,
# `squared_norm`; double, no FMA):
#     t  = q (.) [0, v]                              (Hamilton product, rounded)
#     qi = (w/n2, -x/n2, -y/n2, -z/n2),  n2 = ((w*w + x*x) + y*y) + z*z
#     r  = vec(t (.) qi)                             (Hamilton product, rounded)
#
# What Gappa checks here:
#  (1) ei = fl(c_k / n2) / (c_k / |q|^2) - 1, c_k = +-q_k, for |q| = 1 (WLOG by
#      homogeneity) and the squares on the unit simplex (parametrised as in
#      to_matrix_diag_x.g): |ei| <= 5.0235 u.
#  (2) the composition bound, evaluated with
#        e2 = relative error (normwise, |x||y|) of the second product's vector
#             components  <= 3.03125 u   (product_vec.g proves 3.0235 u),
#        ew, ev = the same for the first product's w and x, y, z components
#             <= 4.03125 u, 3.03125 u    (product_w.g, product_vec.g;
#             t.w = -fl(dot(vec q, v)) and t.vec = fl(q0 v + cross(vec q, v))
#             are the product evaluation orders with one exact product 0),
#        et = sqrt(ew^2 + 3 ev^2)  >= |t~ - t| / (|q||v|)  (2-norm of the 4 errors),
#        |ei| from (1)             >= |qi~ - qi| / |qi|,
#      total = e2 (1 + et)(1 + |ei|) + et + |ei| (1 + et)  <= 14.68 u.
# Hand steps, not checked by Gappa (each a line of algebra):
#   r~ - r = (fl(t~ (.) qi~) - t~ (.) qi~) + (dt (.) qi + t (.) dqi + dt (.) dqi),
#   |(x (.) y)_k| <= |x||y| (each component is a signed sum of x_i y_pi(i):
#   Cauchy-Schwarz), |t| = |q||v|, |qi| = 1/|q|, |t~| <= |t|(1 + et),
#   |qi~| <= |qi|(1 + |ei|); so |r~_k - r_k| / |v| <= total.
# The test checks that the proved bounds of product_w.g and product_vec.g are
# within the values assumed here (the "assumes" lines).
# Model: standard model of fp_model.g (no product/quotient underflows, nothing
# overflows).
#@ -Eprecision=256
#@ -Echange-threshold=0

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
ei = (1 + h) / m3 - 1;
et = sqrt(ew * ew + 3 * ev * ev);
total = e2 * (1 + et) * (1 + |ei|) + et + |ei| * (1 + et);

{ l0 in [0,1] /\ l1 in [0,1] /\ l2 in [0,1]
  /\ |pw| <= 1b-53 /\ |px| <= 1b-53 /\ |py| <= 1b-53 /\ |pz| <= 1b-53
  /\ |g1| <= 1b-53 /\ |g2| <= 1b-53 /\ |g3| <= 1b-53 /\ |h| <= 1b-53
  /\ e2 in [0, 97b-58] /\ ew in [0, 129b-58] /\ ev in [0, 97b-58]
  -> ei * 1b53 in ? /\ total * 1b53 in ? }

ei -> (h - (m3 - 1)) / (1 + (m3 - 1)) { m3 <> 0 };
m3 - 1 -> mu0;
|mu2| <= 385b-60 $ l2;
|mu1| <= 514b-60 $ l1;
|mu0| <= 515b-60 $ l0;
