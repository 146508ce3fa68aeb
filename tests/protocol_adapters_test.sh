#!/usr/bin/env bash
# protocol_adapters_test.sh SOURCE_DIR ADAPTER
#
# A handshake and exact-case test of one library adapter of tools/adapters/
# (ADAPTER: scipy, threejs, glmatrix-float32, glmatrix-array). It catches the
# adapter's layout mistakes (storage order, product order, row- vs column-major
# matrices), not the library's accuracy: every expected answer is exact or
# checked to the derived bound of its operation in the adapter's format (below,
# TOL). It also checks the protocol's framing (tools/PROTOCOL.md):
# the "hello NAME VERSION" greeting, "unsupported" for an operation the
# adapter does not implement, a trailing \r ignored, one answer per request,
# exit on "quit" and on end of input; and that a malformed request (a number
# that is not a hex float, a wrong count of numbers) is answered with one
# "error" line rather than a crash, the adapter serving the next request.
# Exit 77 (skipped) when the library is not available: python3 without scipy,
# node without tools/adapters/js/node_modules (tools/adapters/js/setup).
set -uo pipefail
src="$1"
adapter="$2"
py=/usr/bin/python3

case "$adapter" in
  scipy)
    "$py" -c 'import scipy.spatial.transform' 2>/dev/null || { echo "skip: $py cannot import scipy"; exit 77; }
    cmd="$py $src/tools/adapters/scipy_adapter.py" ;;
  threejs | glmatrix-float32 | glmatrix-array)
    command -v node >/dev/null 2>&1 || { echo "skip: no node"; exit 77; }
    [ -d "$src/tools/adapters/js/node_modules/three" ] && [ -d "$src/tools/adapters/js/node_modules/gl-matrix" ] \
      || { echo "skip: tools/adapters/js/node_modules missing (run tools/adapters/js/setup)"; exit 77; }
    case "$adapter" in
      threejs) cmd="node $src/tools/adapters/js/threejs_adapter.mjs" ;;
      glmatrix-float32) cmd="node $src/tools/adapters/js/glmatrix_adapter.mjs --array-type float32" ;;
      glmatrix-array) cmd="node $src/tools/adapters/js/glmatrix_adapter.mjs --array-type array" ;;
    esac ;;
  *) echo "usage: $0 SOURCE_DIR scipy|threejs|glmatrix-float32|glmatrix-array" >&2; exit 2 ;;
esac

exec "$py" - "$adapter" "$cmd" <<'EOF'
import subprocess, sys

adapter, cmd = sys.argv[1], sys.argv[2]
failures = []

S = "0x1.6a09e667f3bcdp-1"  # sqrt(1/2): (0, 0, S, S) is a quarter turn about z, scalar-last
QZ = "0x0p+0 0x0p+0 %s %s" % (S, S)
I, J, K, ONE = "0x1p+0 0x0p+0 0x0p+0 0x0p+0", "0x0p+0 0x1p+0 0x0p+0 0x0p+0", "0x0p+0 0x0p+0 0x1p+0 0x0p+0", "0x0p+0 0x0p+0 0x0p+0 0x1p+0"
RZ = "0x0p+0 -0x1p+0 0x0p+0 0x1p+0 0x0p+0 0x0p+0 0x0p+0 0x0p+0 0x1p+0"  # row-major R(QZ): x -> y

# (request, check): check is a list of expected numbers (within TOL[operation] U, "pm" allows -q), or a word.
#
# The bounds. U is the adapter's unit roundoff: 2^-24 for glmatrix-float32 (its
# Float32Array rounds every stored value to float), 2^-53 for the others (double).
# Every quaternion below is a basis quaternion (products of 0 and +-1: exact, but
# scipy normalises, so the product's budget is kept) or QZ, whose components S =
# fl(sqrt(1/2)) (to float for glmatrix-float32) make it a quarter turn about z that
# is unit to 2U (2 S^2 = 1 + 2e, |e| <= U). A right answer is then within its
# operation's budget (vectors/README.md, in U: product 4.03125 normwise, rotate 15,
# to_matrix 12, from_matrix 16 of rotation, i.e. 8 per quaternion component, and
# from_euler 40 of rotation and 19.2 of norm, 39.2 per component) plus what the
# non-unit input moves it by (through gradients <= 4: 8U) plus the rounding of the
# expected double (U/2 of a value <= pi/2 for U = 2^-53: 1U); to_euler at b = 0 (far
# from lock) 80 of rotation, which bounds each angle's error there (the Euler rates at
# b = 0 are at most the rotation rate); to_mrp 5 relative of |p| <= 1.
TOL = {"product": 4.03125 + 9, "rotate": 15 + 9, "to_matrix": 12 + 9, "from_matrix": 8 + 9,
       "from_euler": 39.2 + 9, "to_euler": 80 + 9, "to_mrp": 5 + 9}
U = 2.0 ** -24 if adapter == "glmatrix-float32" else 2.0 ** -53
cases = [
    ("product %s %s" % (I, J), [0, 0, 1, 0]),          # i j = k
    ("product %s %s" % (J, I), [0, 0, -1, 0]),         # j i = -k: the operand order
    ("product %s %s" % (ONE, I), [1, 0, 0, 0]),        # 1 i = i: where the scalar is
    ("product %s %s" % (K, K), [0, 0, 0, -1]),         # k k = -1
    ("rotate %s 0x1p+0 0x0p+0 0x0p+0" % QZ, [0, 1, 0]),  # a quarter turn about z takes x to y
    ("rotate %s 0x0p+0 0x0p+0 0x1p+0" % QZ, [0, 0, 1]),
    ("to_matrix %s" % QZ, [0, -1, 0, 1, 0, 0, 0, 0, 1]),  # row-major on the wire
    ("from_matrix %s" % RZ, ("pm", [0, 0, 0.5 ** 0.5, 0.5 ** 0.5])),
    ("no_such_operation 0x1p+0", "unsupported"),
    ("derivative %s 0x1p+0 0x0p+0 0x0p+0" % ONE, "unsupported"),  # no adapter here implements it
    ("product %s %s\r" % (I, J), [0, 0, 1, 0]),        # a trailing \r is ignored
    ("product 0x1p+0 zz 0x0p+0 0x0p+0 %s" % J, "error"),  # malformed: not a hex float
    ("product %s" % I, "error"),                       # malformed: 4 numbers where 8 are due
    ("product %s %s" % (I, J), [0, 0, 1, 0]),          # ... and the adapter still answers
]
if adapter == "scipy":
    cases.append(("product 0x0p+0 0x0p+0 0x0p+0 0x0p+0 %s" % I, "error"))  # scipy raises on a zero norm
# Euler angles (every adapter here has the six intrinsic Tait-Bryan sequences one
# way at least): a quarter turn about z is (pi/2, 0, 0) in intrinsic zyx and
# (0, 0, pi/2) in intrinsic xyz, angles on the wire in the sequence's order.
HALF_PI = "0x1.921fb54442d18p+0"
cases += [
    ("from_euler_intrinsic_zyx %s 0x0p+0 0x0p+0" % HALF_PI, ("pm", [0, 0, 0.5 ** 0.5, 0.5 ** 0.5])),
    ("from_euler_intrinsic_xyz 0x0p+0 0x0p+0 %s" % HALF_PI, ("pm", [0, 0, 0.5 ** 0.5, 0.5 ** 0.5])),
    ("from_euler_intrinsic_yxz 0x0p+0 0x0p+0 %s" % HALF_PI, ("pm", [0, 0, 0.5 ** 0.5, 0.5 ** 0.5])),
]
if adapter == "glmatrix-float32" or adapter == "glmatrix-array":
    cases.append(("to_euler_intrinsic_zyx %s" % QZ, "unsupported"))  # gl-matrix has fromEuler only
else:
    cases += [("to_euler_intrinsic_zyx %s" % QZ, [1.5707963267948966, 0, 0]),
              ("to_euler_intrinsic_xyz %s" % QZ, [0, 0, 1.5707963267948966])]
if adapter == "scipy":  # lowercase (extrinsic) sequences and the modified Rodrigues parameters
    cases += [("to_euler_extrinsic_xyz %s" % QZ, [0, 0, 1.5707963267948966]),
              ("from_euler_extrinsic_zyz %s 0x0p+0 0x0p+0" % HALF_PI, ("pm", [0, 0, 0.5 ** 0.5, 0.5 ** 0.5])),
              ("to_mrp %s" % QZ, [0, 0, 0.41421356237309503]),  # tan(pi/8)
              ("from_rodrigues 0x0p+0 0x0p+0 0x1p+0", "unsupported")]  # no Gibbs vector in scipy 1.10
elif adapter == "threejs":
    cases.append(("to_euler_extrinsic_xyz %s" % QZ, "unsupported"))  # three's orders are intrinsic

def run(lines, quit):
    text = "quatref-protocol 1\n" + "".join(l + "\n" for l in lines) + ("quit\n" if quit else "")
    p = subprocess.run(["/bin/sh", "-c", cmd], input=text.encode(), stdout=subprocess.PIPE, timeout=60)
    return p.returncode, p.stdout.decode(errors="replace").split("\n")

rc, out = run([c[0] for c in cases], True)
hello = out[0].split(" ")
if len(hello) < 3 or hello[0] != "hello" or not hello[1] or not " ".join(hello[2:]).strip():
    failures.append("greeting %r is not 'hello NAME VERSION'" % out[0])
print("greeting:", out[0])
answers = out[1:]
if answers and answers[-1] == "":
    answers = answers[:-1]
if len(answers) != len(cases):
    failures.append("%d answers to %d requests: %r" % (len(answers), len(cases), answers))
for (req, want), got in zip(cases, answers):
    words = got.split(" ")
    if isinstance(want, str):
        ok = words[0] == want and (want != "unsupported" or len(words) == 1)
    else:
        pm = isinstance(want, tuple)
        w = want[1] if pm else want
        try:
            nums = [float.fromhex(x) for x in words[1:]] if words[0] == "ok" else None
        except ValueError:
            nums = None
        op = req.split(" ")[0]
        tol = TOL[next(k for k in TOL if op.startswith(k))] * U
        def close(v):
            return nums is not None and len(nums) == len(v) and all(abs(a - b) <= tol for a, b in zip(nums, v))
        ok = close(w) or (pm and close([-x for x in w]))
    if not ok:
        failures.append("%s -> %r, want %r" % (req.rstrip("\r"), got, want))
if rc != 0:
    failures.append("exit status %d after quit" % rc)

rc, out = run(["product %s %s" % (I, J)], False)  # end of input without quit
if rc != 0 or len([l for l in out if l]) != 2:
    failures.append("at end of input: exit status %d, output %r" % (rc, out))

for f in failures:
    print("FAIL:", f)
print("%s: %d requests, %d failures" % (adapter, len(cases) + 1, len(failures)))
sys.exit(1 if failures else 0)
EOF
