# fp_model.g -- the rounding model the other scripts are written in.
#
## check: float<53,-1074,ne>(x) -/ x <= 1/2^53
#
# What is proved: for binary64 round-to-nearest-even (Gappa's float<ieee_64,ne>,
# subnormals included, no overflow), every real x with
#     2^-1022 < |x| <= 2^1024
# rounds with a relative error of at most u = 2^-53:
#     rnd(x) = x (1 + d),  |d| <= u.
# This is the "standard model" of vectors/README.md ("Budgets"). The other
# scripts in this directory write every rounded operation of the reference's
# double evaluation as  exact_result * (1 + d_k)  with a free |d_k| <= u, which is
# therefore sound whenever no product or quotient lands in the subnormal range
# or overflows (|x| = 2^-1022 and x = 0 are exact: any d works). Sums and
# differences of doubles satisfy the model even when their result is subnormal
# (such a result is exact). Multiplying by 2 and negating are exact.
@rnd = float<ieee_64, ne>;
{ |x| in [0x1.0000000000001p-1022, 1b1024] -> rnd(x) -/ x in ? }
