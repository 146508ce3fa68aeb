#!/usr/bin/env node
// A quatref subject (tools/PROTOCOL.md) for gl-matrix's quat, vec3 and mat3.
//
//     quatref check --exec 'node tools/adapters/js/glmatrix_adapter.mjs --array-type float32' \
//                   --convention hamilton,active,scalar_last
//
// --array-type float32 (the default) keeps gl-matrix's default storage,
// Float32Array; --array-type array calls glMatrix.setMatrixArrayType(Array)
// first, so every quat/vec3/mat3 is a plain array of doubles. Two subjects,
// one file. Inputs are made with quat/vec3/mat3.fromValues and outputs with
// create(), as gl-matrix's users do, so in float32 mode both are rounded to
// float by the library's own storage.
//
// It translates only the layout: quat is [x, y, z, w] (scalar-last), multiply
// is the Hamilton product, vec3.transformQuat and mat3.fromQuat are the active
// rotation, and mat3 is column-major (transposed to and from the wire's
// row-major). Results are never corrected and inputs never normalised;
// gl-matrix raises on nothing, so no input is refused. Operations gl-matrix's
// quat module lacks are answered "unsupported".
import { serve } from "./protocol.mjs";
import { createRequire } from "node:module";
import { glMatrix, quat, vec3, mat3 } from "gl-matrix";

const args = process.argv.slice(2);
const at = args.indexOf("--array-type");
const ARRAY_TYPE = at >= 0 ? args[at + 1] : "float32";
if (ARRAY_TYPE === "array") glMatrix.setMatrixArrayType(Array);
else if (ARRAY_TYPE !== "float32") {
  process.stderr.write(`glmatrix_adapter: --array-type float32|array, not "${ARRAY_TYPE}"\n`);
  process.exit(2);
}
const VERSION = createRequire(import.meta.url)("gl-matrix/package.json").version;

// ---- the operations: wire quaternions are [x, y, z, w], gl-matrix's own order ---

const Q = (a) => quat.fromValues(a[0], a[1], a[2], a[3]);
const V = (v) => vec3.fromValues(v[0], v[1], v[2]);
const M = (m) => mat3.fromValues(m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]);  // row-major -> column-major
const rowMajor = (e) => [e[0], e[3], e[6], e[1], e[4], e[7], e[2], e[5], e[8]];
const arr = (x) => Array.from(x);

const OPERATIONS = {  // name: [input sizes, function]
  add: [[4, 4], (a, b) => arr(quat.add(quat.create(), Q(a), Q(b)))],
  scale: [[1, 4], (s, a) => arr(quat.scale(quat.create(), Q(a), s[0]))],
  conjugate: [[4], (a) => arr(quat.conjugate(quat.create(), Q(a)))],
  product: [[4, 4], (a, b) => arr(quat.multiply(quat.create(), Q(a), Q(b)))],
  squared_norm: [[4], (a) => [quat.squaredLength(Q(a))]],
  norm: [[4], (a) => [quat.length(Q(a))]],
  normalize: [[4], (a) => arr(quat.normalize(quat.create(), Q(a)))],
  inverse: [[4], (a) => arr(quat.invert(quat.create(), Q(a)))],
  from_axis_angle: [[3, 1], (n, t) => arr(quat.setAxisAngle(quat.create(), V(n), t[0]))],
  to_axis_angle: [[4], (q) => {
    const axis = vec3.create();
    const angle = quat.getAxisAngle(axis, Q(q));
    return [...arr(axis), angle];
  }],
  rotate: [[4, 3], (q, v) => arr(vec3.transformQuat(vec3.create(), V(v), Q(q)))],
  to_matrix: [[4], (q) => rowMajor(mat3.fromQuat(mat3.create(), Q(q)))],
  from_matrix: [[9], (m) => arr(quat.fromMat3(quat.create(), M(m)))],
  exp: [[4], (a) => arr(quat.exp(quat.create(), Q(a)))],
  log: [[4], (a) => arr(quat.ln(quat.create(), Q(a)))],
  slerp: [[4, 4, 1], (a, b, t) => arr(quat.slerp(quat.create(), Q(a), Q(b), t[0]))],
  // rotationTo documents "Both vectors are assumed to be unit length": normalised
  // with gl-matrix's own vec3.normalize, nothing else.
  from_two_vectors: [[3, 3], (a, b) =>
    arr(quat.rotationTo(quat.create(), vec3.normalize(vec3.create(), V(a)), vec3.normalize(vec3.create(), V(b))))],
  angle_between: [[4, 4], (a, b) => [quat.getAngle(Q(a), Q(b))]],
};

// Euler angles, one way only: quat.fromEuler(out, x, y, z, order) takes the
// angles about x, y and z in DEGREES and an "intrinsic order" of six ('xyz',
// ..., default 'zyx'; quat.js's JSDoc). gl-matrix has no inverse. The adapter
// places the sequence's angles by axis and converts radians to degrees (one
// rounding each; gl-matrix multiplies by pi/360): layout only.
for (const order of ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx"]) {
  OPERATIONS["from_euler_intrinsic_" + order] = [[3], (a) => {
    const deg = { x: 0, y: 0, z: 0 };
    [...order].forEach((name, i) => { deg[name] = a[i] * (180 / Math.PI); });
    return arr(quat.fromEuler(quat.create(), deg.x, deg.y, deg.z, order));
  }];
}

await serve(`glmatrix-${ARRAY_TYPE} gl-matrix ${VERSION} (${ARRAY_TYPE === "array" ? "Array" : "Float32Array"} storage, node ${process.versions.node})`, OPERATIONS);
