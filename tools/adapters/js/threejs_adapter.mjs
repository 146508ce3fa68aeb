#!/usr/bin/env node
// A quatref subject (tools/PROTOCOL.md) for three.js's THREE.Quaternion.
//
//     quatref check --exec 'node tools/adapters/js/threejs_adapter.mjs' \
//                   --convention hamilton,active,scalar_last
//
// It calls three.js as its users would and translates only the layout:
// Quaternion(x, y, z, w) is scalar-last, its multiply is the Hamilton
// product, Vector3.applyQuaternion and Matrix4.makeRotationFromQuaternion are
// the active rotation, and Matrix4.elements is column-major (Matrix4.set takes
// row-major arguments). Results are never corrected and inputs never
// normalised; three.js raises on nothing, so no input is refused. Operations
// THREE.Quaternion lacks are answered "unsupported".
import * as readline from "node:readline";
import * as THREE from "three";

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

// ---- the operations: wire quaternions are (x, y, z, w), three's own order ------

const Q = (a) => new THREE.Quaternion(a[0], a[1], a[2], a[3]);
const V = (v) => new THREE.Vector3(v[0], v[1], v[2]);
const q4 = (q) => [q.x, q.y, q.z, q.w];

const OPERATIONS = {  // name: [input sizes, function]
  product: [[4, 4], (a, b) => q4(new THREE.Quaternion().multiplyQuaternions(Q(a), Q(b)))],
  conjugate: [[4], (a) => q4(Q(a).conjugate())],
  inverse: [[4], (a) => q4(Q(a).invert())],  // three: "inverts via conjugate, assumed unit length"
  squared_norm: [[4], (a) => [Q(a).lengthSq()]],
  norm: [[4], (a) => [Q(a).length()]],
  normalize: [[4], (a) => q4(Q(a).normalize())],
  from_axis_angle: [[3, 1], (n, t) => q4(new THREE.Quaternion().setFromAxisAngle(V(n), t[0]))],
  rotate: [[4, 3], (q, v) => { const r = V(v).applyQuaternion(Q(q)); return [r.x, r.y, r.z]; }],
  to_matrix: [[4], (q) => {
    const e = new THREE.Matrix4().makeRotationFromQuaternion(Q(q)).elements;  // column-major 4x4
    return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]];
  }],
  from_matrix: [[9], (m) => {
    const M = new THREE.Matrix4().set(m[0], m[1], m[2], 0, m[3], m[4], m[5], 0, m[6], m[7], m[8], 0, 0, 0, 0, 1);
    return q4(new THREE.Quaternion().setFromRotationMatrix(M));
  }],
  slerp: [[4, 4, 1], (a, b, t) => q4(Q(a).slerp(Q(b), t[0]))],
  angle_between: [[4, 4], (a, b) => [Q(a).angleTo(Q(b))]],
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
  if (line.startsWith("quatref-protocol")) process.stdout.write(`hello threejs three.js r${THREE.REVISION} (node ${process.versions.node})\n`);
  else if (line === "quit") break;
  else if (line) process.stdout.write(answer(line) + "\n");
}
rl.close();
process.stdin.destroy();
