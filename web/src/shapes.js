// SPDX-License-Identifier: BSD-3-Clause
// three.js meshes for the scene's primitive shapes. The scene is z-up like the problem file;
// three.js builds cylinders and capsules along y, so those are turned onto z.
import * as THREE from 'three';

/// A geometry for a shape description {type, size | radius, length} of the scene JSON.
export function shapeGeometry(shape) {
  switch (shape.type) {
    case 'box':
      return new THREE.BoxGeometry(shape.size[0], shape.size[1], shape.size[2]);
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, 32, 16);
    case 'cylinder':
      return new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 40).rotateX(Math.PI / 2);
    case 'capsule':
      return new THREE.CapsuleGeometry(shape.radius, shape.length, 8, 24).rotateX(Math.PI / 2);
    default:
      throw new Error(`sast view: unknown shape type '${shape.type}'`);
  }
}

/// Sets an Object3D's pose from [x, y, z, qx, qy, qz, qw].
export function setPose(object, p) {
  object.position.set(p[0], p[1], p[2]);
  object.quaternion.set(p[3], p[4], p[5], p[6]);
}

const qa = new THREE.Quaternion();
const qb = new THREE.Quaternion();

/// Sets an Object3D's pose to the interpolation of poses a and b at u in [0, 1]: straight line
/// for the position, slerp for the rotation.
export function setPoseBetween(object, a, b, u) {
  if (u <= 0 || a === b) return setPose(object, a);
  object.position.set(a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u);
  qa.set(a[3], a[4], a[5], a[6]);
  qb.set(b[3], b[4], b[5], b[6]);
  object.quaternion.slerpQuaternions(qa, qb, u);
}

/// A distinct, saturated colour for object i.
export function objectColor(i) {
  return new THREE.Color().setHSL((i * 0.61803398875) % 1, 0.75, 0.5);
}
