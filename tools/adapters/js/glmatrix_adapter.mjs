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
import * as readline from "node:readline";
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

// ---- C99 hexadecimal floating point (the protocol's numbers) -------------------

function parseHex(s) {
  const m = /^([+-]?)(?:(inf|infinity|nan)|0[xX]([0-9a-fA-F]*)(?:\.([0-9a-fA-F]*))?[pP]([+-]?\d+))$/i.exec(s);
  if (!m || (m[3] === undefined && m[2] === undefined)) throw new Error(`not a hex float: "${s}"`);
  const neg = m[1] === "-";
  if (m[2] !== undefined) {
    if (m[2].toLowerCase() === "nan") return NaN;
    return neg ? -Infinity : Infinity;
  }
  const ip = m[3] || "", fp = m[4] || "";
  if (ip.length + fp.length === 0) throw new Error(`not a hex float: "${s}"`);
  const mant = BigInt("0x" + (ip + fp || "0"));
  let e = parseInt(m[5], 10) - 4 * fp.length;
  let v;
  if (mant === 0n) v = 0;
  else {
    const bits = mant.toString(2).length;
    // x in [1, 2) exactly (the checker sends at most 53 significant bits), value x 2^E
    const x = Number(mant) / 2 ** (bits - 1);
    const E = e + bits - 1;
    if (E > 1023) v = Infinity;
    else if (E >= -1022) v = x * 2 ** E;
    else if (E < -1100) v = 0;
    else v = (x * 2 ** (E + 1074)) * 2 ** -1074;  // one rounding into the subnormals
  }
  return neg ? -v : v;
}

function formatHex(x) {
  if (Number.isNaN(x)) return "nan";
  if (x === Infinity) return "inf";
  if (x === -Infinity) return "-inf";
  const dv = new DataView(new ArrayBuffer(8));
  dv.setFloat64(0, x);
  const hi = dv.getUint32(0), lo = dv.getUint32(4);
  const sign = hi >>> 31 ? "-" : "";
  const bexp = (hi >>> 20) & 0x7ff;
  const frac = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  if (bexp === 0 && frac === 0n) return sign + "0x0p+0";
  let digits = frac.toString(16).padStart(13, "0").replace(/0+$/, "");
  const lead = bexp === 0 ? "0" : "1";
  const e = bexp === 0 ? -1022 : bexp - 1023;
  return `${sign}0x${lead}${digits ? "." + digits : ""}p${e < 0 ? "-" : "+"}${Math.abs(e)}`;
}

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
  angle_between: [[4, 4], (a, b) => [quat.getAngle(Q(a), Q(b))]],
};

function answer(line) {
  const words = line.split(" ").filter((w) => w.length > 0);
  const op = words[0];
  if (!Object.hasOwn(OPERATIONS, op)) return "unsupported";
  const [sizes, fn] = OPERATIONS[op];
  let nums;
  try {
    nums = words.slice(1).map(parseHex);
  } catch (e) {
    return "error malformed request: " + e.message;
  }
  const need = sizes.reduce((s, n) => s + n, 0);
  if (nums.length !== need) return `error malformed request: ${op} takes ${need} numbers, got ${nums.length}`;
  const inputs = [];
  let k = 0;
  for (const n of sizes) { inputs.push(nums.slice(k, k + n)); k += n; }
  try {
    return "ok " + fn(...inputs).map(formatHex).join(" ");
  } catch (e) {
    return "error " + String(e && e.message ? e.message : e).replace(/\s+/g, " ");
  }
}

const rl = readline.createInterface({ input: process.stdin, crlfDelay: Infinity, terminal: false });
for await (const raw of rl) {
  const line = raw.replace(/\r$/, "").trim();
  if (line.startsWith("quatref-protocol")) process.stdout.write(`hello glmatrix-${ARRAY_TYPE} gl-matrix ${VERSION} (${ARRAY_TYPE === "array" ? "Array" : "Float32Array"} storage, node ${process.versions.node})\n`);
  else if (line === "quit") break;
  else if (line) process.stdout.write(answer(line) + "\n");
}
rl.close();
process.stdin.destroy();
