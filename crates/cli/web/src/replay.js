// The replay page of `lunar-leap replay`: one rollout (and an optional ghost) of the robot's
// configuration, drawn with three.js. The data is the JSON in <script id="replay-data">; see
// crates/cli/src/replay/scene.rs for its fields. World frame: z up, metres.
//
// URL hash (read at load): `#frame=K` shows frame K paused; `camera=follow|orbit`.

import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { ConvexGeometry } from "three/addons/geometries/ConvexGeometry.js";

const STAGE_COLOURS = [0xe4572e, 0x2e86de, 0xf3a712, 0x3aa655]; // takeoff, flight, landing, recovery

// three.js geometry of one shape view (cylinders and capsules along z, as in the model)
function geometry(s) {
  switch (s.kind) {
    case "box":
      return new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]);
    case "sphere":
      return new THREE.SphereGeometry(s.size[0], 20, 14);
    case "cylinder":
      return new THREE.CylinderGeometry(s.size[0], s.size[0], s.size[1], 24).rotateX(Math.PI / 2);
    case "capsule":
      return new THREE.CapsuleGeometry(s.size[0], s.size[1], 6, 16).rotateX(Math.PI / 2);
    case "hull":
      return new ConvexGeometry(s.points.map((p) => new THREE.Vector3(p[0], p[1], p[2])));
    default:
      return null;
  }
}

// One robot: a group per body holding its shapes at their body-frame placements.
function robot(scene, data, ghost) {
  const bodies = data.bodies.map((b, i) => {
    const group = new THREE.Group();
    for (const s of b.shapes) {
      const g = geometry(s);
      if (!g) continue;
      const colour = i === 0 ? 0x555b66 : s.role === "visual" ? 0x9aa3b0 : 0xb8c0cc;
      const m = new THREE.MeshStandardMaterial({
        color: ghost ? 0x8fb8ff : colour,
        roughness: 0.6,
        metalness: 0.1,
        transparent: ghost,
        opacity: ghost ? 0.35 : 1,
        depthWrite: !ghost,
      });
      const mesh = new THREE.Mesh(g, m);
      mesh.position.set(s.p[0], s.p[1], s.p[2]);
      mesh.quaternion.set(s.q[0], s.q[1], s.q[2], s.q[3]);
      mesh.castShadow = !ghost;
      group.add(mesh);
    }
    scene.add(group);
    return group;
  });
  return bodies;
}

// The trunk's path (the free flyer's position, q[0..3]), coloured by stage.
function path(scene, track, nq, opacity) {
  const n = track.t.length;
  const pos = new Float32Array(3 * n);
  const col = new Float32Array(3 * n);
  const c = new THREE.Color();
  for (let k = 0; k < n; k++) {
    const o = k * nq;
    pos.set([track.q[o], track.q[o + 1], track.q[o + 2]], 3 * k);
    c.setHex(STAGE_COLOURS[track.stage[k]]);
    col.set([c.r, c.g, c.b], 3 * k);
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.BufferAttribute(pos, 3));
  g.setAttribute("color", new THREE.BufferAttribute(col, 3));
  const line = new THREE.Line(
    g,
    new THREE.LineBasicMaterial({ vertexColors: true, transparent: opacity < 1, opacity }),
  );
  scene.add(line);
}

function terrain(scene, t) {
  if (t.ground) {
    const g = new THREE.Mesh(
      new THREE.PlaneGeometry(400, 400),
      new THREE.MeshStandardMaterial({ color: 0xd8d2c4, roughness: 1 }),
    );
    g.receiveShadow = true;
    scene.add(g);
    const grid = new THREE.GridHelper(400, 400, 0xb5ad9c, 0xc7c0b0);
    grid.rotateX(Math.PI / 2);
    grid.position.z = 0.001;
    scene.add(grid);
  }
  for (const b of t.boxes) {
    const m = new THREE.Mesh(
      new THREE.BoxGeometry(b.size[0], b.size[1], b.size[2]),
      new THREE.MeshStandardMaterial({ color: 0xa7a39a, roughness: 0.9 }),
    );
    m.position.set(b.center[0], b.center[1], b.center[2]);
    m.receiveShadow = true;
    m.castShadow = true;
    scene.add(m);
  }
}

// A pool of contact-force arrows.
function arrows(scene, n, colour) {
  const pool = [];
  for (let k = 0; k < n; k++) {
    const a = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.1, colour);
    a.visible = false;
    scene.add(a);
    pool.push(a);
  }
  return pool;
}

// Index of the last frame of `track` at or before time t (its times increase).
function frameAt(track, t) {
  let lo = 0;
  let hi = track.t.length - 1;
  if (t >= track.t[hi]) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (track.t[mid] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// Forward kinematics of frame k (as lunar_dynamics::forward_kinematics_placements): each
// body's world pose = its parent's ∘ parent_from_joint ∘ the joint's motion by q.
const _local = new THREE.Matrix4();
const _joint = new THREE.Matrix4();
const _axis = new THREE.Vector3();
const _quat = new THREE.Quaternion();
const _one = new THREE.Vector3(1, 1, 1);
function pose(groups, data, track, k) {
  const q = track.q;
  const o = k * data.nq;
  data.bodies.forEach((b, i) => {
    const base = new THREE.Matrix4().compose(
      new THREE.Vector3(b.p[0], b.p[1], b.p[2]),
      new THREE.Quaternion(b.q[0], b.q[1], b.q[2], b.q[3]),
      _one,
    );
    const x = o + b.idx_q;
    if (b.joint === "free") {
      _quat.set(q[x + 3], q[x + 4], q[x + 5], q[x + 6]).normalize();
      _local.compose(new THREE.Vector3(q[x], q[x + 1], q[x + 2]), _quat, _one);
    } else if (b.joint === "revolute") {
      _axis.set(b.axis[0], b.axis[1], b.axis[2]);
      _local.multiplyMatrices(base, _joint.makeRotationAxis(_axis, q[x]));
    } else if (b.joint === "prismatic") {
      _local.multiplyMatrices(
        base,
        _joint.makeTranslation(b.axis[0] * q[x], b.axis[1] * q[x], b.axis[2] * q[x]),
      );
    } else {
      _local.copy(base);
    }
    const g = groups[i];
    if (b.parent >= 0) g.matrix.multiplyMatrices(groups[b.parent].matrix, _local);
    else g.matrix.copy(_local);
    g.matrix.decompose(g.position, g.quaternion, g.scale);
  });
}

function forces(pool, track, k, scale) {
  const c = track.contacts[k] || [];
  const dir = new THREE.Vector3();
  pool.forEach((a, i) => {
    if (6 * i + 5 >= c.length) {
      a.visible = false;
      return;
    }
    const f = c.slice(6 * i, 6 * i + 6);
    dir.set(f[3], f[4], f[5]);
    const len = dir.length() * scale;
    if (len < 1e-4) {
      a.visible = false;
      return;
    }
    a.position.set(f[0], f[1], f[2]);
    a.setDirection(dir.normalize());
    a.setLength(len, Math.min(0.05, 0.3 * len), Math.min(0.03, 0.2 * len));
    a.visible = true;
  });
}

function hashParams() {
  const out = {};
  for (const kv of window.location.hash.replace(/^#/, "").split("&")) {
    const [k, v] = kv.split("=");
    if (k) out[k] = v;
  }
  return out;
}

function main() {
  const data = JSON.parse(document.getElementById("replay-data").textContent);
  const main = data.rollouts[0];
  const ghostTrack = data.rollouts[1];
  const nq = data.nq;
  const n = main.t.length;
  const el = (id) => document.getElementById(id);

  const view = el("view");
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.shadowMap.enabled = true;
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f6f8);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8574, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(-3, -6, 10);
  sun.castShadow = true;
  sun.shadow.mapSize.set(2048, 2048);
  Object.assign(sun.shadow.camera, { left: -4, right: 4, top: 4, bottom: -4, near: 0.1, far: 40 });
  scene.add(sun);
  scene.add(sun.target);

  terrain(scene, data.terrain);
  const bodies = robot(scene, data, false);
  path(scene, main, nq, 1);
  const pool = arrows(scene, data.max_contacts, 0xd62728);
  let ghost = null;
  let ghostPool = null;
  if (ghostTrack) {
    ghost = robot(scene, data, true);
    path(scene, ghostTrack, nq, 0.35);
    ghostPool = arrows(scene, data.max_contacts, 0x7fa7ff);
    el("ghost-label").textContent = "ghost: " + ghostTrack.label;
  }

  const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 200);
  camera.up.set(0, 0, 1);
  const trunk0 = new THREE.Vector3(main.q[0], main.q[1], main.q[2]);
  camera.position.set(trunk0.x + 0.6, trunk0.y - 3.2, trunk0.z + 1.0);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(trunk0);
  controls.update();

  const params = hashParams();
  let mode = params.camera === "orbit" ? "orbit" : "follow";
  let frame = Math.max(0, Math.min(n - 1, parseInt(params.frame || "0", 10) || 0));
  let playing = !("frame" in params);
  let t = main.t[frame];
  let last = null;

  const slider = el("slider");
  slider.max = String(n - 1);
  el("frame-count").textContent = String(n);
  el("title").textContent = data.title;
  el("camera").value = mode;

  function resize() {
    const w = view.clientWidth;
    const h = view.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(1, h);
    camera.updateProjectionMatrix();
  }

  function show(k) {
    frame = k;
    pose(bodies, data, main, k);
    forces(pool, main, k, data.force_scale_m_per_n);
    const s = main.stage[k];
    const hex = "#" + STAGE_COLOURS[s].toString(16).padStart(6, "0");
    const stage = el("stage");
    stage.textContent = data.stages[s];
    stage.style.background = hex;
    bodies[0].children.forEach((m) => m.material.emissive.setHex(STAGE_COLOURS[s]).multiplyScalar(0.35));
    if (ghost) {
      const g = frameAt(ghostTrack, main.t[k]);
      pose(ghost, data, ghostTrack, g);
      forces(ghostPool, ghostTrack, g, data.force_scale_m_per_n);
    }
    slider.value = String(k);
    el("time").textContent = main.t[k].toFixed(2) + " s";
    el("frame-index").textContent = String(k);
    // every body's world position, for the browser test's check of this kinematics
    el("probe").textContent = bodies.map((b) => b.position.toArray().map((v) => v.toFixed(6)).join(" ")).join(";");
    if (mode === "follow") {
      const p = bodies[0].position;
      camera.position.add(new THREE.Vector3().subVectors(p, controls.target));
      controls.target.copy(p);
    }
    sun.position.set(bodies[0].position.x - 3, bodies[0].position.y - 6, 10);
    sun.target.position.copy(bodies[0].position);
    controls.update();
    renderer.render(scene, camera);
  }

  function tick(now) {
    if (playing && last !== null) {
      t += ((now - last) / 1000) * parseFloat(el("speed").value);
      if (t > main.t[n - 1]) t = main.t[0];
      const k = frameAt(main, t);
      if (k !== frame) show(k);
    }
    last = now;
    controls.update();
    renderer.render(scene, camera);
    requestAnimationFrame(tick);
  }

  const play = el("play");
  const setPlaying = (p) => {
    playing = p;
    play.textContent = p ? "pause" : "play";
  };
  play.addEventListener("click", () => setPlaying(!playing));
  slider.addEventListener("input", () => {
    setPlaying(false);
    t = main.t[parseInt(slider.value, 10)];
    show(parseInt(slider.value, 10));
  });
  el("camera").addEventListener("change", (e) => {
    mode = e.target.value;
  });
  window.addEventListener("keydown", (e) => {
    if (e.key === " ") setPlaying(!playing);
    if (e.key === "ArrowRight") show(Math.min(n - 1, frame + 1));
    if (e.key === "ArrowLeft") show(Math.max(0, frame - 1));
  });
  window.addEventListener("resize", () => {
    resize();
    renderer.render(scene, camera);
  });

  resize();
  setPlaying(playing);
  show(frame);
  document.body.dataset.ready = "1";
  requestAnimationFrame(tick);
}

main();
