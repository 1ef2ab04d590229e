// SPDX-License-Identifier: BSD-3-Clause
// The sast replay viewer. `sast view` writes one HTML file holding the scene as JSON in
// <script id="sast-scene" type="application/json"> (format in src/sast/io/html_view.h) and this
// bundle. Everything kinematic was computed by sast: a frame lists the world pose of every
// robot collision shape and of the held object, so the viewer only places meshes.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import { buildPanel } from './panel.js';
import { objectColor, setPose, setPoseBetween, shapeGeometry } from './shapes.js';
import css from './viewer.css';

const FRAMES_PER_SECOND = 30;  // playback rate at speed 1 of a plan without timing

function readScene() {
  const element = document.getElementById('sast-scene');
  if (!element) throw new Error('sast view: the page holds no scene data');
  const scene = JSON.parse(element.textContent);
  if (scene.format !== 'sast-view/1') throw new Error(`sast view: unknown scene format '${scene.format}'`);
  // Split each frame's flat link pose list into one [x, y, z, qx, qy, qz, qw] per shape.
  for (const frame of scene.frames) {
    const flat = frame.links || [];
    frame.linkPoses = [];
    for (let i = 0; i + 7 <= flat.length; i += 7) frame.linkPoses.push(flat.slice(i, i + 7));
  }
  return scene;
}

/// A frame is part of a continuous arm motion (and so is interpolated towards the next one)
/// when both it and the next frame are TRANSIT or TRANSFER frames.
function isMotion(frame) {
  return frame.phase === 'transit' || frame.phase === 'transfer';
}

class Viewer {
  constructor(data, container) {
    this.data = data;
    this.time = 0;  // in frames, fractional while playing
    this.playing = false;
    this.speed = 1;
    this.listeners = [];

    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    container.appendChild(this.renderer.domElement);
    this.container = container;

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xe9edf2);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.render());

    this.addLights();
    this.addStatic();
    this.addObjects();
    this.addRobot();
    this.addGhosts();
    this.fitCamera();

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    this.setTime(0);
    this.renderer.setAnimationLoop((ms) => this.tick(ms));
  }

  get frameCount() {
    return this.data.frames.length;
  }

  /// True when every frame has its time (a timed plan): playback then runs in real time.
  get timed() {
    if (this.isTimed === undefined) this.isTimed = this.data.frames.every((frame) => typeof frame.t === 'number');
    return this.isTimed;
  }

  /// Seconds into the plan at fractional frame x (timed plans).
  secondsAt(x) {
    const frames = this.data.frames;
    const i = Math.min(Math.floor(x), frames.length - 1);
    if (i >= frames.length - 1) return frames[frames.length - 1].t;
    return frames[i].t + (x - i) * (frames[i + 1].t - frames[i].t);
  }

  /// The fractional frame at `seconds` into the plan (timed plans).
  frameAt(seconds) {
    const frames = this.data.frames;
    let lo = 0;
    let hi = frames.length - 1;
    if (seconds >= frames[hi].t) return hi;
    while (hi - lo > 1) {  // frames[lo].t <= seconds < frames[hi].t
      const mid = (lo + hi) >> 1;
      if (frames[mid].t <= seconds) lo = mid; else hi = mid;
    }
    const span = frames[hi].t - frames[lo].t;
    return lo + (span > 0 ? (seconds - frames[lo].t) / span : 0);
  }

  addLights() {
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(1.5, -1.0, 3.0);
    sun.castShadow = true;
    sun.shadow.mapSize.set(2048, 2048);
    const s = sun.shadow.camera;
    s.left = s.bottom = -1.5;
    s.right = s.top = 1.5;
    s.near = 0.1;
    s.far = 8;
    sun.shadow.bias = -0.0005;
    this.scene.add(sun);
    this.scene.add(sun.target);
  }

  addStatic() {
    this.obstacles = [];
    for (const obstacle of this.data.obstacles) {
      const material = new THREE.MeshStandardMaterial({ color: 0xb9a78f, roughness: 0.85 });
      const mesh = new THREE.Mesh(shapeGeometry(obstacle.shape), material);
      setPose(mesh, obstacle.pose);
      mesh.receiveShadow = true;
      mesh.castShadow = true;
      mesh.name = obstacle.name;
      this.scene.add(mesh);
      this.obstacles.push(mesh);
    }
    // A floor grid under everything static, and the world axes (x red, y green, z blue).
    const floor = new THREE.Box3();
    for (const mesh of this.obstacles) floor.expandByObject(mesh);
    const grid = new THREE.GridHelper(4, 40, 0xb4bac4, 0xcfd4db);
    grid.rotateX(Math.PI / 2);
    grid.position.z = floor.isEmpty() ? 0 : Math.min(0, floor.min.z) - 0.001;
    this.scene.add(grid);
    this.scene.add(new THREE.AxesHelper(0.15));
  }

  addObjects() {
    this.objects = this.data.objects.map((object, i) => {
      const material = new THREE.MeshStandardMaterial({ color: objectColor(i), roughness: 0.5 });
      const mesh = new THREE.Mesh(shapeGeometry(object.shape), material);
      mesh.castShadow = true;
      mesh.receiveShadow = true;
      mesh.name = object.name;
      this.scene.add(mesh);
      return mesh;
    });
  }

  addRobot() {
    this.robot = new THREE.Group();
    this.links = [];
    const links = this.data.robot ? this.data.robot.links : [];
    const material = new THREE.MeshStandardMaterial({ color: 0xd9dde3, roughness: 0.45, metalness: 0.1 });
    for (const link of links) {
      const mesh = new THREE.Mesh(shapeGeometry(link.shape), material);
      mesh.castShadow = true;
      mesh.name = link.link;
      this.robot.add(mesh);
      this.links.push(mesh);
    }
    this.scene.add(this.robot);
  }

  /// Start ghosts are outlines, goal ghosts translucent solids with outlines.
  addGhosts() {
    const make = (arrangement, filled) => {
      const group = new THREE.Group();
      this.data.objects.forEach((object, i) => {
        const geometry = shapeGeometry(object.shape);
        const color = objectColor(i);
        const holder = new THREE.Group();
        if (filled) {
          holder.add(new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({
            color, transparent: true, opacity: 0.45, depthWrite: false })));
        }
        holder.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 30),
          new THREE.LineBasicMaterial({ color: color.clone().multiplyScalar(0.7) })));
        setPose(holder, arrangement[i]);
        group.add(holder);
      });
      group.visible = false;
      this.scene.add(group);
      return group;
    };
    this.ghosts = { start: make(this.data.start, false), goal: make(this.data.goal, true) };
  }

  fitCamera() {
    const box = new THREE.Box3();
    for (const arrangement of this.data.arrangements) {
      for (const p of arrangement) box.expandByPoint(new THREE.Vector3(p[0], p[1], p[2]));
    }
    this.applyFrame(0, 0);
    box.expandByObject(this.robot);
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(0.4, box.getSize(new THREE.Vector3()).length() / 2);
    const direction = new THREE.Vector3(1.0, -0.85, 0.65).normalize();
    this.controls.target.copy(centre);
    // Far enough for the bounding sphere to fit the vertical field of view, with a margin.
    const distance = 1.1 * radius / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2));
    this.camera.position.copy(centre).addScaledVector(direction, distance);
    this.camera.near = radius / 50;
    this.camera.far = radius * 50;
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = `${w}px`;
    this.renderer.domElement.style.height = `${h}px`;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  /// World pose of object o in frame f.
  objectPose(f, o) {
    const frame = this.data.frames[f];
    if (frame.held && this.data.plan.steps[frame.step].object === o) return frame.held;
    return this.data.arrangements[frame.arrangement][o];
  }

  /// Places everything as at frame i, moved the fraction u towards frame i + 1.
  applyFrame(i, u) {
    const frames = this.data.frames;
    const a = frames[i];
    const j = Math.min(i + 1, frames.length - 1);
    if (!(u > 0 && j !== i && isMotion(a) && isMotion(frames[j]))) u = 0;
    const b = frames[j];
    const heldObject = a.held ? this.data.plan.steps[a.step].object : -1;
    this.objects.forEach((mesh, o) => {
      setPoseBetween(mesh, this.objectPose(i, o), this.objectPose(j, o), u);
      mesh.material.emissive.setHex(o === heldObject ? 0x331a00 : 0x000000);
    });
    this.links.forEach((mesh, k) => {
      if (a.linkPoses[k]) setPoseBetween(mesh, a.linkPoses[k], b.linkPoses[k] || a.linkPoses[k], u);
    });
  }

  setTime(t) {
    this.time = Math.min(Math.max(t, 0), this.frameCount - 1);
    const i = Math.floor(this.time);
    this.applyFrame(i, this.time - i);
    for (const listener of this.listeners) listener(this);
    this.render();
  }

  /// The frame index shown (the integer part of the playback time).
  get frame() {
    return Math.floor(this.time);
  }

  setFrame(i) {
    this.pause();
    this.setTime(i);
  }

  play() {
    if (this.frameCount < 2) return;
    if (this.time >= this.frameCount - 1) this.time = 0;
    this.playing = true;
    this.lastTick = undefined;
    for (const listener of this.listeners) listener(this);
  }

  pause() {
    this.playing = false;
    for (const listener of this.listeners) listener(this);
  }

  tick(ms) {
    if (!this.playing) return;
    const dt = this.lastTick === undefined ? 0 : Math.min(0.1, (ms - this.lastTick) / 1000);
    this.lastTick = ms;
    const t = this.timed ? this.frameAt(this.secondsAt(this.time) + dt * this.speed)
      : this.time + dt * FRAMES_PER_SECOND * this.speed;
    if (t >= this.frameCount - 1) {
      this.setTime(this.frameCount - 1);
      this.pause();
    } else {
      this.setTime(t);
    }
  }

  setGhost(which, visible) {
    this.ghosts[which].visible = visible;
    this.render();
  }

  setRobotVisible(visible) {
    this.robot.visible = visible;
    this.render();
  }

  /// Where object o's centre is drawn now, in CSS pixels from the canvas's top left corner.
  objectScreenPosition(o) {
    const p = this.objects[o].position.clone().project(this.camera);
    const canvas = this.renderer.domElement;
    return { x: (p.x + 1) / 2 * canvas.clientWidth, y: (1 - p.y) / 2 * canvas.clientHeight };
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }
}

function main() {
  const style = document.createElement('style');
  style.textContent = css;
  document.head.appendChild(style);
  const app = document.createElement('div');
  app.id = 'sast-app';
  const view = document.createElement('div');
  view.id = 'sast-view';
  app.appendChild(view);
  document.body.appendChild(app);

  const data = readScene();
  const viewer = new Viewer(data, view);
  app.appendChild(buildPanel(viewer));

  // Test and scripting hooks: jump to a frame, query the frame count, read the scene data.
  window.sastViewer = {
    get frameCount() { return viewer.frameCount; },
    get frame() { return viewer.frame; },
    get timed() { return viewer.timed; },
    get seconds() { return viewer.timed ? viewer.secondsAt(viewer.time) : null; },
    setFrame: (i) => viewer.setFrame(i),
    play: () => viewer.play(),
    pause: () => viewer.pause(),
    objectScreenPosition: (o) => viewer.objectScreenPosition(o),
    data,
  };
  requestAnimationFrame(() => {
    window.__sastReady = true;
    document.documentElement.dataset.sastReady = 'true';
  });
}

try {
  main();
} catch (error) {
  console.error(error);
  document.body.textContent = String(error);
}
