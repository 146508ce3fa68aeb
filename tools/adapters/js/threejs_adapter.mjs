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
import { serve } from "./protocol.mjs";
import * as THREE from "three";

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
  // setFromUnitVectors documents "vFrom and vTo are assumed to be normalized": the
  // inputs are normalised with three's own Vector3.normalize(), nothing else.
  from_two_vectors: [[3, 3], (a, b) => q4(new THREE.Quaternion().setFromUnitVectors(V(a).normalize(), V(b).normalize()))],
};

// Euler angles: THREE.Euler(x, y, z, order) holds the angle about each axis and
// an order of six ('XYZ', ...); Matrix4.makeRotationFromEuler builds R_x R_y R_z
// for 'XYZ' (three's docs: rotations "about its X axis, then its Y axis and
// finally its Z axis", local axes): intrinsic. setFromQuaternion goes through
// the matrix (setFromRotationMatrix: asin(clamp(m13)), lock taken when
// |m13| >= 0.9999999, then the third angle is 0); Quaternion.setFromEuler is
// quaternion direct. Angles on the wire are in the sequence's order; three's
// are by axis, so the adapter places them (layout only).
const AXES = ["x", "y", "z"];
for (const order of ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]) {
  const ax = [...order.toLowerCase()];
  const seq = "intrinsic_" + order.toLowerCase();
  OPERATIONS["to_euler_" + seq] = [[4], (q) => {
    const e = new THREE.Euler().setFromQuaternion(Q(q), order);
    return ax.map((a) => e[a]);
  }];
  OPERATIONS["from_euler_" + seq] = [[3], (a) => {
    const byAxis = {};
    ax.forEach((name, i) => { byAxis[name] = a[i]; });
    const e = new THREE.Euler(...AXES.map((n) => byAxis[n]), order);
    return q4(new THREE.Quaternion().setFromEuler(e));
  }];
}

await serve(`threejs three.js r${THREE.REVISION} (node ${process.versions.node})`, OPERATIONS);
