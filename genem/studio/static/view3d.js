// The 3D view: the MuJoCo scene's own geoms (sent by the server from genem/sim/models), posed each frame from
// the body poses the server computed with MuJoCo's kinematics, the light geoms coloured from the trajectory.
// Coordinates are MuJoCo's: z up, metres.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

function quat(q) { return new THREE.Quaternion(q[1], q[2], q[3], q[0]); }  // MuJoCo (w, x, y, z)

function geometryOf(g) {
  const s = g.size;
  switch (g.type) {
    case "box": return new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2]);
    case "sphere": return new THREE.SphereGeometry(s[0], 24, 16);
    case "ellipsoid": return new THREE.SphereGeometry(1, 24, 16).scale(s[0], s[1], s[2]);
    case "capsule": return new THREE.CapsuleGeometry(s[0], 2 * s[1], 6, 16).rotateX(Math.PI / 2);
    case "cylinder": return new THREE.CylinderGeometry(s[0], s[0], 2 * s[1], 32).rotateX(Math.PI / 2);
    default: return null;
  }
}

export class View3D {
  constructor(container, { interactive = true } = {}) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xdfe6ee);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(2, 3, 6);
    this.scene.add(sun);
    // the floor as the clip's: a checker of 1 m squares in two greys
    const checker = new THREE.DataTexture(new Uint8Array([214, 214, 209, 255, 179, 184, 189, 255,
                                                          179, 184, 189, 255, 214, 214, 209, 255]), 2, 2);
    checker.colorSpace = THREE.SRGBColorSpace;
    checker.magFilter = THREE.NearestFilter;
    checker.wrapS = checker.wrapT = THREE.RepeatWrapping;
    checker.repeat.set(20, 20);  // 40 m across, 2 texels a repeat: 1 m a square
    checker.needsUpdate = true;
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(40, 40),
                                 new THREE.MeshStandardMaterial({ map: checker, roughness: 1 }));
    floor.position.z = -0.002;
    this.scene.add(floor);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.05, 200);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(-3, 3.2, 2.6);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.enabled = interactive;
    this.controls.addEventListener("change", () => this.render());
    this.root = new THREE.Group();
    this.scene.add(this.root);
    this.bodies = new Map();
    this.lightMaterials = [];
    this.frames = null;
    this.frame = 0;
    this.geometryKey = null;
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = this.container.clientWidth || 320, h = this.container.clientHeight || 240;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  clear() {
    this.root.clear();
    this.bodies.clear();
    this.lightMaterials = [];
    this.frames = null;
    this.geometryKey = null;
    this.render();
  }

  /** Build the scene's bodies from the server's geometry (only when it changed: the same robot, people and
   * walls keep their meshes, so a re-simulated run only swaps the poses). */
  setGeometry(geometry) {
    const key = JSON.stringify([geometry.robot, geometry.geoms.length, geometry.people]);
    if (key === this.geometryKey) return false;
    this.root.clear();
    this.bodies.clear();
    this.lightMaterials = [];
    for (const b of geometry.bodies) {
      const group = new THREE.Group();
      group.name = b.name;
      this.bodies.set(b.id, group);
      this.root.add(group);
    }
    for (const g of geometry.geoms) {
      const geom = geometryOf(g);
      if (!geom) continue;
      const [r, gr, b, a] = g.rgba;
      const colour = new THREE.Color().setRGB(r, gr, b, THREE.SRGBColorSpace);
      const material = new THREE.MeshStandardMaterial({ color: colour, roughness: 0.65, metalness: 0.05,
                                                        transparent: a < 1, opacity: a });
      if (g.emission > 0) material.emissive = colour.clone().multiplyScalar(g.emission * 0.6);
      if (g.light) this.lightMaterials.push(material);
      const mesh = new THREE.Mesh(geom, material);
      mesh.name = g.name;
      mesh.position.set(...g.pos);
      mesh.quaternion.copy(quat(g.quat));
      this.bodies.get(g.body)?.add(mesh);
    }
    this.geometryKey = key;
    return true;
  }

  /** A run: geometry and per-frame poses (frames.pos / frames.quat rows, frames.light colours). */
  load(geometry, frames, { keepCamera = false } = {}) {
    const rebuilt = this.setGeometry(geometry);
    this.frames = frames;
    if (rebuilt || !keepCamera) this.frameCamera();
    this.setFrame(Math.min(this.frame, frames.t.length - 1), false);  // the caller's setTime draws it
  }

  frameCamera() {
    // a 3/4 view from ahead and to the right of the robot, as the rendered clip's camera, holding everyone's path
    const f = this.frames;
    if (!f) return;
    // the robot's whole path, and each person where they come nearest to it and while they are within 3 m
    const box = new THREE.Box3();
    const names = f.bodies.map((id) => (this.bodies.get(id) || {}).name || "");
    const robot = names.indexOf("robot");
    const people = names.map((n, k) => (/^person\d+$/.test(n) ? k : -1)).filter((k) => k >= 0);
    const nearest = new Map();
    for (let i = 0; i < f.t.length; i += Math.max(1, Math.floor(f.t.length / 100))) {
      const p = f.pos[i];
      const rx = robot >= 0 ? p[3 * robot] : 0, ry = robot >= 0 ? p[3 * robot + 1] : 0;
      box.expandByPoint(new THREE.Vector3(rx, ry, 0));
      for (const k of people) {
        const d = Math.hypot(p[3 * k] - rx, p[3 * k + 1] - ry);
        if (d < 3) box.expandByPoint(new THREE.Vector3(p[3 * k], p[3 * k + 1], 0));
        if (!nearest.has(k) || d < nearest.get(k)[0]) nearest.set(k, [d, p[3 * k], p[3 * k + 1]]);
      }
    }
    for (const [, x, y] of nearest.values()) box.expandByPoint(new THREE.Vector3(x, y, 0));
    box.expandByScalar(0.6);
    const centre = box.getCenter(new THREE.Vector3());
    centre.z = 0.55;
    const size = box.getSize(new THREE.Vector3());
    const dist = Math.min(10, Math.max(3.4, 0.6 * Math.max(size.x, size.y) / Math.tan((this.camera.fov * Math.PI) / 360)));
    // MuJoCo's camera looks along azimuth 135 degrees, 30 degrees down: it stands at azimuth -45 from the centre
    const az = (-45 * Math.PI) / 180, el = (30 * Math.PI) / 180;
    this.camera.position.set(centre.x + dist * Math.cos(el) * Math.cos(az),
                             centre.y + dist * Math.cos(el) * Math.sin(az),
                             centre.z + dist * Math.sin(el));
    this.controls.target.copy(centre);
    this.controls.update();
  }

  get duration() { return this.frames ? this.frames.t[this.frames.t.length - 1] : 0; }

  setTime(t) {
    if (!this.frames) return;
    this.setFrame(Math.round(t * this.frames.fps));
  }

  setFrame(i, draw = true) {
    const f = this.frames;
    if (!f) return;
    i = Math.max(0, Math.min(f.t.length - 1, i | 0));
    this.frame = i;
    const pos = f.pos[i], q = f.quat[i];
    f.bodies.forEach((id, k) => {
      const body = this.bodies.get(id);
      if (!body) return;
      body.position.set(pos[3 * k], pos[3 * k + 1], pos[3 * k + 2]);
      body.quaternion.set(q[4 * k + 1], q[4 * k + 2], q[4 * k + 3], q[4 * k]);
    });
    const [r, g, b] = f.light[i];
    for (const m of this.lightMaterials) {
      m.color.setRGB(r, g, b, THREE.SRGBColorSpace);
      m.emissive.setRGB(r, g, b, THREE.SRGBColorSpace).multiplyScalar(0.8);
    }
    if (draw) this.render();
  }

  /** For tests and the benchmark: a body's world position now. */
  bodyPosition(name) {
    for (const body of this.bodies.values()) if (body.name === name) return body.position.toArray();
    return null;
  }

  bodyQuaternion(name) {
    for (const body of this.bodies.values()) if (body.name === name) return body.quaternion.toArray();
    return null;
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.rendered = (this.rendered || 0) + 1;
  }
}
