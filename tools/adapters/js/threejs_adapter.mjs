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
};

await serve(`threejs three.js r${THREE.REVISION} (node ${process.versions.node})`, OPERATIONS);
