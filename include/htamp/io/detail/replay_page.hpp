#pragma once
// Private to io/: the style and the script of the replay page that io/replay_html.hpp writes
// (docs/viewer.md). The script reads the page's embedded data (#htamp-data), computes forward
// kinematics itself from the embedded joint tree, draws with three.js r111 (the global THREE), and
// writes its state into #htamp-state for tests and links.

namespace htamp::io::detail {

inline constexpr const char* replay_page_css = R"htamp_page(
html, body { margin: 0; height: 100%; overflow: hidden; background: #dfe3e8; font: 13px/1.35 system-ui, sans-serif; }
#htamp-view { position: absolute; inset: 0; }
#htamp-view canvas { display: block; }
#htamp-panel { position: absolute; left: 10px; top: 10px; width: 330px; padding: 8px 10px; border-radius: 6px;
  background: rgba(255, 255, 255, 0.88); box-shadow: 0 1px 4px rgba(0, 0, 0, 0.25); color: #1d2733; }
#htamp-panel h1 { font-size: 14px; margin: 0 0 4px; }
#htamp-panel .action { font-weight: 600; }
#htamp-panel .row { display: flex; gap: 4px; align-items: center; margin-top: 6px; }
#htamp-panel button { min-width: 30px; padding: 2px 6px; font: inherit; cursor: pointer; }
#htamp-panel input[type=range] { flex: 1; }
#htamp-panel .keys { color: #556; font-size: 11px; margin-top: 6px; }
#htamp-panel .error { color: #b00020; white-space: pre-wrap; }
)htamp_page";

// Runs before anything else: every script error is recorded in the page's DOM state.
inline constexpr const char* replay_page_error_hook = R"htamp_page(
window.htampErrors = [];
window.htampRecordError = function (message) {
  window.htampErrors.push(String(message));
  var el = document.getElementById('htamp-state'), s = {};
  try { s = JSON.parse(el.textContent || '{}'); } catch (e) { s = {}; }
  s.errors = window.htampErrors.slice();
  el.textContent = JSON.stringify(s);
};
window.onerror = function (message, source, line, column) {
  window.htampRecordError(message + ' (line ' + line + ':' + column + ')');
};
)htamp_page";

inline constexpr const char* replay_page_js = R"htamp_page(
(function () {
'use strict';
const D = JSON.parse(document.getElementById('htamp-data').textContent);
const stateEl = document.getElementById('htamp-state');
const robot = D.robot, scene = D.scene, actions = D.actions, states = D.states;

// ---- URL parameters: #action=N&config=K&camera=top&robot=0&panel=0&bench=1&play=1 ----------------
function readParams() {
  const out = {};
  const text = (location.hash || '').replace(/^#/, '') + '&' + (location.search || '').replace(/^\?/, '');
  for (const part of text.split('&')) {
    if (!part) continue;
    const eq = part.indexOf('=');
    const k = decodeURIComponent(eq < 0 ? part : part.slice(0, eq));
    out[k] = eq < 0 ? '1' : decodeURIComponent(part.slice(eq + 1));
  }
  return out;
}
const params = readParams();

// ---- rigid transforms: {R: row-major 3x3, t: [3]} -----------------------------------------------
function identity() { return { R: [1, 0, 0, 0, 1, 0, 0, 0, 1], t: [0, 0, 0] }; }
function fromPose7(p) {  // [x, y, z, qw, qx, qy, qz]
  let w = p[3], x = p[4], y = p[5], z = p[6];
  const n = Math.hypot(w, x, y, z) || 1; w /= n; x /= n; y /= n; z /= n;
  return { R: [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
               2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
               2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
           t: [p[0], p[1], p[2]] };
}
function fromPlanar(x, y, yaw, z) {
  const c = Math.cos(yaw), s = Math.sin(yaw);
  return { R: [c, -s, 0, s, c, 0, 0, 0, 1], t: [x, y, z || 0] };
}
function mul(a, b) {
  const A = a.R, B = b.R, R = new Array(9);
  for (let i = 0; i < 3; ++i)
    for (let j = 0; j < 3; ++j) R[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
  const t = [0, 0, 0];
  for (let i = 0; i < 3; ++i) t[i] = A[3 * i] * b.t[0] + A[3 * i + 1] * b.t[1] + A[3 * i + 2] * b.t[2] + a.t[i];
  return { R: R, t: t };
}
function inverse(a) {
  const R = a.R, Rt = [R[0], R[3], R[6], R[1], R[4], R[7], R[2], R[5], R[8]];
  return { R: Rt, t: [-(Rt[0] * a.t[0] + Rt[1] * a.t[1] + Rt[2] * a.t[2]),
                      -(Rt[3] * a.t[0] + Rt[4] * a.t[1] + Rt[5] * a.t[2]),
                      -(Rt[6] * a.t[0] + Rt[7] * a.t[1] + Rt[8] * a.t[2])] };
}
function axisAngle(u, q) {  // rotation by q about unit axis u
  const c = Math.cos(q), s = Math.sin(q), v = 1 - c, x = u[0], y = u[1], z = u[2];
  return { R: [c + x * x * v, x * y * v - z * s, x * z * v + y * s,
               y * x * v + z * s, c + y * y * v, y * z * v - x * s,
               z * x * v - y * s, z * y * v + x * s, c + z * z * v], t: [0, 0, 0] };
}
function toPose7(T) {  // quaternion w, x, y, z (w >= 0) from the rotation matrix
  const m = T.R, tr = m[0] + m[4] + m[8];
  let w, x, y, z;
  if (tr > 0) {
    const s = Math.sqrt(tr + 1) * 2; w = s / 4; x = (m[7] - m[5]) / s; y = (m[2] - m[6]) / s; z = (m[3] - m[1]) / s;
  } else if (m[0] > m[4] && m[0] > m[8]) {
    const s = Math.sqrt(1 + m[0] - m[4] - m[8]) * 2; w = (m[7] - m[5]) / s; x = s / 4; y = (m[1] + m[3]) / s; z = (m[2] + m[6]) / s;
  } else if (m[4] > m[8]) {
    const s = Math.sqrt(1 + m[4] - m[0] - m[8]) * 2; w = (m[2] - m[6]) / s; x = (m[1] + m[3]) / s; y = s / 4; z = (m[5] + m[7]) / s;
  } else {
    const s = Math.sqrt(1 + m[8] - m[0] - m[4]) * 2; w = (m[3] - m[1]) / s; x = (m[2] + m[6]) / s; y = (m[5] + m[7]) / s; z = s / 4;
  }
  if (w < 0) { w = -w; x = -x; y = -y; z = -z; }
  return [T.t[0], T.t[1], T.t[2], w, x, y, z];
}
function yawOf(T) { return Math.atan2(T.R[3], T.R[0]); }
function wrap(a) { while (a > Math.PI) a -= 2 * Math.PI; while (a < -Math.PI) a += 2 * Math.PI; return a; }

// ---- forward kinematics: one walk down the embedded joint tree ----------------------------------
// A configuration is [base x, y, z, qw, qx, qy, qz, joints in the plan's joint_names order...].
const bodies = robot.bodies.map(function (b) {
  return { type: b.type, parent: b.parent, origin: fromPose7(b.origin), axis: b.axis, col: b.col };
});
const frameIndex = {};
robot.frames.forEach(function (f, i) { frameIndex[f.name] = i; });
const frames = robot.frames.map(function (f) { return { body: f.body, origin: fromPose7(f.origin) }; });
function forwardKinematics(config) {
  const world = new Array(bodies.length);
  for (let j = 0; j < bodies.length; ++j) {
    const b = bodies[j];
    if (b.parent < 0) { world[j] = b.type === 'floating' ? fromPose7(config) : identity(); continue; }
    const q = b.col >= 0 ? config[7 + b.col] : 0;
    let T = mul(world[b.parent], b.origin);
    if (b.type === 'revolute') T = mul(T, axisAngle(b.axis, q));
    else if (b.type === 'prismatic') T = mul(T, { R: [1, 0, 0, 0, 1, 0, 0, 0, 1], t: [b.axis[0] * q, b.axis[1] * q, b.axis[2] * q] });
    world[j] = T;
  }
  return world;
}
function framePose(world, name) { const f = frames[frameIndex[name]]; return mul(world[f.body], f.origin); }

// The walking posture: every joint at rest, the root above the walking base.
const restJoints = new Array(robot.joints).fill(0);
robot.bodies.forEach(function (b) { if (b.col >= 0) restJoints[b.col] = b.rest; });
const baseToRoot = fromPose7(robot.base_T_root);
function placeConfig(joints, rootInBase, x, y, yaw) {
  return toPose7(mul(fromPlanar(x, y, yaw), rootInBase)).concat(joints);
}

// ---- the timeline: every action's configurations, walking sampled per footstep ------------------
// Progress along a route counts turning as well as walking (a footstep turns the robot or moves
// it), so that the base keeps pace with the footsteps also where the robot turns on the spot.
const TURN_METRES_PER_RADIAN = 0.3;
function segmentLength(a, b) {
  return Math.hypot(b[0] - a[0], b[1] - a[1]) + TURN_METRES_PER_RADIAN * Math.abs(wrap(b[2] - a[2]));
}
function routeLength(route) {
  let L = 0;
  for (let i = 1; i < route.length; ++i) L += segmentLength(route[i - 1], route[i]);
  return L;
}
function alongRoute(route, s) {  // the planar pose at fraction s of the route's progress
  const L = routeLength(route);
  if (route.length < 2 || L <= 1e-12) return route[route.length - 1].slice();
  let d = s * L;
  for (let i = 1; i < route.length; ++i) {
    const a = route[i - 1], b = route[i], l = segmentLength(a, b);
    if (d <= l || i === route.length - 1) {
      const u = l > 1e-12 ? Math.min(1, Math.max(0, d / l)) : 1;
      return [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + wrap(b[2] - a[2]) * u];
    }
    d -= l;
  }
  return route[route.length - 1].slice();
}

const hand = robot.hand_frame;
let posture = { joints: restJoints, rootInBase: baseToRoot };
let grasp = null;
const timeline = [];  // global frame -> {action, config}
actions.forEach(function (a, i) {
  a.posture = posture;  // what the robot carries into this action (walking uses it)
  a.graspIn = grasp;
  if (a.route) {
    a.count = Math.max(2, a.footsteps.length + 1);
    a.length = routeLength(a.route);
  } else {
    a.count = Math.max(1, a.configs.length);
    if (a.type === 'pick') grasp = fromPose7(a.grasp);
    a.graspOut = grasp;
    if (a.configs.length) {
      const last = a.configs[a.configs.length - 1];
      posture = { joints: last.slice(7), rootInBase: mul(inverse(fromPlanar(a.stance[0], a.stance[1], a.stance[2])), fromPose7(last)) };
    }
    if (a.switch_at === undefined) {
      // A press changes the button where the palm is lowest along the trajectory.
      let best = 0, z = Infinity;
      a.configs.forEach(function (c, k) {
        const h = framePose(forwardKinematics(c), hand).t[2];
        if (h < z) { z = h; best = k; }
      });
      a.switch_at = best;
    }
  }
  a.firstFrame = timeline.length;
  for (let k = 0; k < a.count; ++k) timeline.push({ action: i, config: k });
});
if (!timeline.length) timeline.push({ action: -1, config: 0 });
// Footsteps shown at (action, config): the last STEP_WINDOW of those of the last move before this
// action (the walk that led here) and the first `config` of this move's if it is one (configuration
// k of a move stands after its k-th step). Older ones are left out: a move can have hundreds of
// overlapping footprints where the robot turns on the spot, which cost a software renderer more than
// the whole robot; the route lines keep the whole history.
const STEP_WINDOW = 48;
(function () {
  let previous = -1;
  actions.forEach(function (a, i) {
    a.previousMove = previous;
    if (a.route) previous = i;
  });
})();
function footstepView(ai, k) {
  if (ai < 0) return [];
  const a = actions[ai];
  let list = a.previousMove >= 0 ? actions[a.previousMove].footsteps : [];
  if (a.route) list = list.concat(a.footsteps.slice(0, Math.min(k, a.footsteps.length)));
  return list.slice(-STEP_WINDOW);
}

// The configuration at action a, configuration k + u (u in [0, 1): towards the next one).
function configAt(a, k, u) {
  if (a.route) {
    const p = alongRoute(a.route, Math.min(1, (k + u) / (a.count - 1)));
    return placeConfig(a.posture.joints, a.posture.rootInBase, p[0], p[1], p[2]);
  }
  if (!a.configs.length)
    return placeConfig(a.posture.joints, a.posture.rootInBase, a.stance[0], a.stance[1], a.stance[2]);
  const c0 = a.configs[k];
  if (!(u > 0) || k + 1 >= a.configs.length) return c0;
  const c1 = a.configs[k + 1], out = c0.slice();
  for (let i = 0; i < out.length; ++i) out[i] = c0[i] + (c1[i] - c0[i]) * u;
  const n = Math.hypot(out[3], out[4], out[5], out[6]) || 1;  // (quaternion nlerp)
  for (let i = 3; i < 7; ++i) out[i] /= n;
  return out;
}
function startConfig() {
  const s = scene.start;
  return placeConfig(restJoints, baseToRoot, s[0], s[1], s[2]);
}
// The world state shown at (a, k): before the action, or after it from its switch point on.
function worldAt(ai, k) {
  if (ai < 0) return { state: states[0], held: null, grasp: null };
  const a = actions[ai];
  if (a.route) return { state: states[ai], held: states[ai].held, grasp: a.graspIn };
  const after = k >= a.switch_at;
  if (a.type === 'pick') return { state: after ? states[ai + 1] : states[ai], held: after ? a.object : null, grasp: a.graspOut };
  if (a.type === 'place') return { state: after ? states[ai + 1] : states[ai], held: after ? null : a.object, grasp: a.graspIn };
  return { state: after ? states[ai + 1] : states[ai], held: states[ai].held, grasp: a.graspIn };
}
// Durations for playback: standing configurations by their largest joint motion, walking by distance.
function frameSeconds(a, k) {
  if (!a) return 0.5;
  if (a.route) return Math.max(0.05, a.length / (a.count - 1) / 0.3);
  if (k + 1 >= a.configs.length) return 0.25;
  let m = 0;
  const c0 = a.configs[k], c1 = a.configs[k + 1];
  for (let i = 7; i < c0.length; ++i) m = Math.max(m, Math.abs(c1[i] - c0[i]));
  return Math.min(1.0, Math.max(0.03, m / 0.8));
}

// ---- the scene -----------------------------------------------------------------------------------
let renderer = null, view3d = null;
const container = document.createElement('div');
container.id = 'htamp-view';
document.body.appendChild(container);
const errors = window.htampErrors;
let antialias = false;
// A software rasterizer (SwiftShader, llvmpipe) draws without multisampling unless aa=1 asks for it.
function softwareRenderer() {
  try {
    const gl = document.createElement('canvas').getContext('webgl');
    const info = gl && gl.getExtension('WEBGL_debug_renderer_info');
    const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
    return /swiftshader|llvmpipe|software/i.test(name);
  } catch (e) { return false; }
}
function hasWebGL() {
  try { const c = document.createElement('canvas'); return !!(c.getContext('webgl') || c.getContext('experimental-webgl')); }
  catch (e) { return false; }
}
function setMatrix(obj, T) {
  const R = T.R, t = T.t;
  obj.matrix.set(R[0], R[1], R[2], t[0], R[3], R[4], R[5], t[1], R[6], R[7], R[8], t[2], 0, 0, 0, 1);
  obj.matrixWorldNeedsUpdate = true;
}
function buildScene() {
  const T3 = THREE;
  const s3 = new T3.Scene();
  s3.background = new T3.Color(0xdfe3e8);
  s3.add(new T3.HemisphereLight(0xffffff, 0x6b6359, 0.75));
  const sun = new T3.DirectionalLight(0xffffff, 0.55);
  sun.position.set(-3, -4, 8);
  s3.add(sun);
  const lambert = function (color, extra) { return new T3.MeshLambertMaterial(Object.assign({ color: color }, extra || {})); };
  const placed = function (geom, mat, x, y, z, yaw) {
    const m = new T3.Mesh(geom, mat);
    m.position.set(x, y, z); m.rotation.z = yaw || 0;
    s3.add(m);
    return m;
  };
  const room = scene.room, w = room.max[0] - room.min[0], h = room.max[1] - room.min[1];
  const cx = (room.min[0] + room.max[0]) / 2, cy = (room.min[1] + room.max[1]) / 2;
  placed(new T3.PlaneBufferGeometry(w, h), lambert(0xf4f1ea), cx, cy, 0);
  const grid = new T3.GridHelper(Math.max(w, h), Math.round(Math.max(w, h) * 2), 0xc9c3b6, 0xe2ddd2);
  grid.rotation.x = Math.PI / 2; grid.position.set(cx, cy, 0.001);
  if (w === h) s3.add(grid);
  const wallMat = lambert(0x9aa3ad);
  const t = 0.05, wh = 0.3;
  placed(new T3.BoxBufferGeometry(w + 2 * t, t, wh), wallMat, cx, room.min[1] - t / 2, wh / 2);
  placed(new T3.BoxBufferGeometry(w + 2 * t, t, wh), wallMat, cx, room.max[1] + t / 2, wh / 2);
  placed(new T3.BoxBufferGeometry(t, h, wh), wallMat, room.min[0] - t / 2, cy, wh / 2);
  placed(new T3.BoxBufferGeometry(t, h, wh), wallMat, room.max[0] + t / 2, cy, wh / 2);
  const obstacleMat = lambert(0x7d8590), tableMat = lambert(0xb8a07e);
  scene.obstacles.forEach(function (o) { placed(new T3.BoxBufferGeometry(o.size[0], o.size[1], o.size[2]), obstacleMat, o.pose[0], o.pose[1], o.size[2] / 2, o.pose[2]); });
  scene.tables.forEach(function (o) { placed(new T3.BoxBufferGeometry(o.size[0], o.size[1], o.size[2]), tableMat, o.pose[0], o.pose[1], o.size[2] / 2, o.pose[2]); });
  const objects = {};
  scene.objects.forEach(function (o) {
    let c;
    try { c = new T3.Color(); c.setStyle(o.color || 'gray'); } catch (e) { c = new T3.Color(0x888888); }
    const m = new T3.Mesh(new T3.BoxBufferGeometry(o.size[0], o.size[1], o.size[2]), lambert(c));
    m.matrixAutoUpdate = false;
    s3.add(m);
    objects[o.name] = m;
  });
  const buttons = {};
  const onMat = lambert(0x2fbf4a, { emissive: 0x145a20 }), offMat = lambert(0xa33a32);
  scene.buttons.forEach(function (b) {
    const g = new T3.CylinderBufferGeometry(0.045, 0.045, 0.025, 24);
    g.rotateX(Math.PI / 2);
    buttons[b.name] = placed(g, offMat, b.position[0], b.position[1], b.position[2] - 0.0125);
  });
  const fields = {};
  // Enabled: translucent and outlined; disabled: only a faint outline where it would be.
  const fieldOn = lambert(0x3aa0ff, { transparent: true, opacity: 0.3, depthWrite: false });
  const fieldOff = new T3.MeshBasicMaterial({ transparent: true, opacity: 0, depthWrite: false });
  const edgeOn = new T3.LineBasicMaterial({ color: 0x2a60b0 }), edgeOff = new T3.LineBasicMaterial({ color: 0xaab4c0 });
  scene.fields.forEach(function (f) {
    const g = new T3.BoxBufferGeometry(f.size[0], f.size[1], f.size[2]);
    const solid = placed(g, fieldOn, f.pose[0], f.pose[1], f.size[2] / 2, f.pose[2]);
    const edges = new T3.LineSegments(new T3.EdgesGeometry(g), edgeOn);
    solid.add(edges);
    fields[f.name] = { solid: solid, edges: edges };
  });
  // Footsteps: a flat rectangle each, one instanced mesh per foot (one draw call each) holding the
  // footsteps on show (footstepView), refilled when they change.
  const feet = {};
  [['left', 0x4f7fd8], ['right', 0xe07b39]].forEach(function (side) {
    // (a geometry each: r111 keys the instance attributes by geometry)
    const m = new T3.InstancedMesh(new T3.PlaneBufferGeometry(robot.foot[0], robot.foot[1]),
                                   new T3.MeshBasicMaterial({ color: side[1] }), STEP_WINDOW);
    m.frustumCulled = false;
    m.count = 0;
    s3.add(m);
    feet[side[0]] = m;
  });
  // The route lines of every move, faint: one line set (one draw call).
  const routePoints = [];
  actions.forEach(function (a) {
    if (!a.route) return;
    for (let i = 1; i < a.route.length; ++i)
      routePoints.push(new T3.Vector3(a.route[i - 1][0], a.route[i - 1][1], 0.006), new T3.Vector3(a.route[i][0], a.route[i][1], 0.006));
  });
  if (routePoints.length)
    s3.add(new T3.LineSegments(new T3.BufferGeometry().setFromPoints(routePoints), new T3.LineBasicMaterial({ color: 0x8a8f99 })));
  // The robot: its collision shapes, each under its body's transform.
  const robotGroup = new T3.Group();
  s3.add(robotGroup);
  const robotMat = lambert(0xc3c8d0), handMat = lambert(0x8f99a8);
  const handBody = frames[frameIndex[hand]].body;
  const bodyNodes = bodies.map(function () {
    const n = new T3.Group();
    n.matrixAutoUpdate = false;
    robotGroup.add(n);
    return n;
  });
  // Each body's shapes merged into one mesh (one draw call per body), placed in the body's frame.
  const perBody = bodies.map(function () { return []; });
  robot.shapes.forEach(function (s) {
    const parts = [];
    if (s.kind === 'box') parts.push([new T3.BoxBufferGeometry(s.size[0], s.size[1], s.size[2]), 0]);
    else if (s.kind === 'sphere') parts.push([new T3.SphereBufferGeometry(s.size[0], 16, 12), 0]);
    else if (s.kind === 'cylinder' || s.kind === 'capsule') {
      const c = new T3.CylinderBufferGeometry(s.size[0], s.size[0], s.size[1], 20);
      c.rotateX(Math.PI / 2);
      parts.push([c, 0]);
      if (s.kind === 'capsule')
        for (const z of [-s.size[1] / 2, s.size[1] / 2]) parts.push([new T3.SphereBufferGeometry(s.size[0], 16, 12), z]);
    } else if (s.kind === 'hull') {
      const pos = [];
      s.faces.forEach(function (f) { for (const v of f) pos.push(s.vertices[v][0], s.vertices[v][1], s.vertices[v][2]); });
      const g = new T3.BufferGeometry();
      g.setAttribute('position', new T3.Float32BufferAttribute(pos, 3));
      g.computeVertexNormals();
      parts.push([g, 0]);
    }
    const place = new T3.Object3D();
    setMatrix(place, fromPose7(s.origin));
    parts.forEach(function (part) {
      const g = part[0].index ? part[0].toNonIndexed() : part[0];
      if (part[1]) g.translate(0, 0, part[1]);
      g.applyMatrix(place.matrix);
      perBody[s.body].push(g);
    });
  });
  perBody.forEach(function (list, j) {
    if (!list.length) return;
    let n = 0;
    list.forEach(function (g) { n += g.attributes.position.count; });
    const pos = new Float32Array(3 * n), nor = new Float32Array(3 * n);
    let at = 0;
    list.forEach(function (g) {
      pos.set(g.attributes.position.array, 3 * at);
      nor.set(g.attributes.normal.array, 3 * at);
      at += g.attributes.position.count;
    });
    const merged = new T3.BufferGeometry();
    merged.setAttribute('position', new T3.BufferAttribute(pos, 3));
    merged.setAttribute('normal', new T3.BufferAttribute(nor, 3));
    bodyNodes[j].add(new T3.Mesh(merged, j === handBody ? handMat : robotMat));
  });
  return { scene: s3, objects: objects, buttons: buttons, fields: fields, onMat: onMat, offMat: offMat,
           fieldOn: fieldOn, fieldOff: fieldOff, edgeOn: edgeOn, edgeOff: edgeOff,
           feet: feet, robotGroup: robotGroup, bodyNodes: bodyNodes };
}

// ---- cameras: orbit (drag, right-drag or shift-drag pans, wheel zooms) and a fixed top view --------
const orbit = { target: [0, 0, 0.8], radius: 7, azimuth: -2.2, elevation: 0.6 };
function resetOrbit() {
  const r = scene.room;
  orbit.target = [(r.min[0] + r.max[0]) / 2, (r.min[1] + r.max[1]) / 2, 0.6];
  orbit.radius = 0.95 * Math.max(r.max[0] - r.min[0], r.max[1] - r.min[1]) + 1.5;
  orbit.azimuth = -2.1; orbit.elevation = 0.75;
  if (follow) { orbit.radius = 5.5; followRobot(shown); }
}
let topView = params.camera === 'top';
let follow = params.follow !== '0';  // the orbit's centre moves with the robot
function followRobot(p) {
  if (!follow || !p) return;
  orbit.target = [p.world[0].t[0], p.world[0].t[1], 0.7];
}
function width() { return Math.max(1, container.clientWidth || window.innerWidth || 800); }
function height() { return Math.max(1, container.clientHeight || window.innerHeight || 600); }
function camera() {
  const W = width(), H = height();
  if (topView) {
    // The room's centre in the middle, the whole room with 5% margin each side, +x right, +y up.
    const r = scene.room, s = Math.min(W / ((r.max[0] - r.min[0]) * 1.1), H / ((r.max[1] - r.min[1]) * 1.1));
    const c = new THREE.OrthographicCamera(-W / 2 / s, W / 2 / s, H / 2 / s, -H / 2 / s, 0.1, 100);
    c.position.set((r.min[0] + r.max[0]) / 2, (r.min[1] + r.max[1]) / 2, 30);
    c.up.set(0, 1, 0);
    c.lookAt((r.min[0] + r.max[0]) / 2, (r.min[1] + r.max[1]) / 2, 0);
    return c;
  }
  const c = new THREE.PerspectiveCamera(45, W / H, 0.05, 200);
  const ce = Math.cos(orbit.elevation);
  c.position.set(orbit.target[0] + orbit.radius * ce * Math.cos(orbit.azimuth),
                 orbit.target[1] + orbit.radius * ce * Math.sin(orbit.azimuth),
                 orbit.target[2] + orbit.radius * Math.sin(orbit.elevation));
  c.up.set(0, 0, 1);
  c.lookAt(orbit.target[0], orbit.target[1], orbit.target[2]);
  return c;
}

// ---- showing one moment of the plan --------------------------------------------------------------
let cursor = 0, phase = 0;  // global frame index and the fraction towards the next one
let shown = null;           // what was last computed (for the DOM state)
resetOrbit();
function objectMatrix(p) { return fromPlanar(p[0], p[1], p[3], p[2]); }
function pose(frame, u) {
  const f = timeline[frame], a = actions[f.action];
  const config = a ? configAt(a, f.config, u) : startConfig();
  const world = forwardKinematics(config);
  const palm = framePose(world, hand);
  const w = worldAt(f.action, f.config);
  const blocks = {};
  for (const name in w.state.objects) {
    const T = name === w.held && w.grasp ? mul(palm, w.grasp) : objectMatrix(w.state.objects[name].pose);
    blocks[name] = T;
  }
  return { frame: frame, action: f.action, config: f.config, configuration: config, world: world, palm: palm,
           blocks: blocks, state: w.state, held: w.held };
}
let shownSteps = [];
function applyToScene(p) {
  if (!view3d) return;
  p.world.forEach(function (T, j) { setMatrix(view3d.bodyNodes[j], T); });
  for (const name in p.blocks) if (view3d.objects[name]) setMatrix(view3d.objects[name], p.blocks[name]);
  for (const name in view3d.buttons) view3d.buttons[name].material = p.state.buttons[name] === 'active' ? view3d.onMat : view3d.offMat;
  for (const name in view3d.fields) {
    const f = view3d.fields[name], on = !!p.state.fields[name];
    f.solid.material = on ? view3d.fieldOn : view3d.fieldOff;
    f.edges.material = on ? view3d.edgeOn : view3d.edgeOff;
  }
  const steps = footstepView(p.action, p.config);
  if (steps.length !== shownSteps.length || steps[0] !== shownSteps[0] || steps[steps.length - 1] !== shownSteps[shownSteps.length - 1]) {
    const n = { left: 0, right: 0 }, M = new THREE.Matrix4();
    steps.forEach(function (f) {
      const c = Math.cos(f.pose[2]), s = Math.sin(f.pose[2]);
      M.set(c, -s, 0, f.pose[0], s, c, 0, f.pose[1], 0, 0, 1, 0.003, 0, 0, 0, 1);
      view3d.feet[f.foot === 'left' ? 'left' : 'right'].setMatrixAt(n[f.foot === 'left' ? 'left' : 'right']++, M);
    });
    for (const side of ['left', 'right']) {
      view3d.feet[side].count = n[side];
      view3d.feet[side].instanceMatrix.needsUpdate = true;
    }
    shownSteps = steps;
  }
  view3d.robotGroup.visible = params.robot !== '0';
}
function render() {
  if (!renderer) return;
  renderer.render(view3d.scene, camera());
}

// ---- the DOM state: what tests and links read ---------------------------------------------------
const frameTimes = { median: null, kinematics: null, render: null, frames: 0 };
function round(v, d) { const m = Math.pow(10, d); return Math.round(v * m) / m; }
function writeState(p) {
  const a = actions[p.action];
  const blocks = {};
  for (const name in p.blocks) blocks[name] = p.blocks[name].t.map(function (v) { return round(v, 6); });
  const base = toPose7(p.world[0]);
  const s = {
    ready: true,
    scenario: scene.name,
    action: p.action, config: p.config, configs: a ? a.count : 1,
    frame: p.frame, frames: timeline.length,
    action_name: a ? a.label : 'start', action_type: a ? a.type : 'start',
    palm_frame: hand, palm_pose: toPose7(p.palm).map(function (v) { return round(v, 9); }),
    base_pose: base.map(function (v) { return round(v, 6); }),
    held: p.held || null,
    footsteps_shown: footstepView(p.action, p.config).length,
    blocks: blocks, fields: p.state.fields, buttons: p.state.buttons,
    camera: topView ? 'top' : 'orbit', robot_shown: params.robot !== '0',
    webgl: !!renderer, antialias: antialias,
    frame_ms_median: frameTimes.median, frame_ms_frames: frameTimes.frames,
    frame_ms_kinematics: frameTimes.kinematics, frame_ms_render: frameTimes.render,
    errors: errors.slice()
  };
  stateEl.textContent = JSON.stringify(s);
}

// ---- the panel ----------------------------------------------------------------------------------
const panel = document.createElement('div');
panel.id = 'htamp-panel';
panel.innerHTML =
  '<h1></h1><div class="action"></div><div class="config"></div>' +
  '<div class="row"><button data-do="first" title="start (Home)">|&lt;</button>' +
  '<button data-do="prevAction" title="previous action (PageUp, p)">&lt;&lt;</button>' +
  '<button data-do="prevConfig" title="previous configuration (Left)">&lt;</button>' +
  '<button data-do="play" title="play / pause (Space)" class="play">play</button>' +
  '<button data-do="nextConfig" title="next configuration (Right)">&gt;</button>' +
  '<button data-do="nextAction" title="next action (PageDown, n)">&gt;&gt;</button>' +
  '<button data-do="last" title="end (End)">&gt;|</button></div>' +
  '<div class="row"><input type="range" min="0" step="1" value="0"></div>' +
  '<div class="row">speed <select></select> <label><input type="checkbox" class="top"> top view (t)</label>' +
  '<label><input type="checkbox" class="follow"> follow (f)</label></div>' +
  '<div class="keys">Space play/pause &middot; &larr;/&rarr; configuration &middot; PgUp/PgDn or p/n action &middot; ' +
  'Home/End &middot; +/- speed &middot; t top view &middot; f follow the robot &middot; r reset view &middot; drag to orbit, right-drag to pan, wheel to zoom</div>' +
  '<div class="error"></div>';
if (params.panel !== '0') document.body.appendChild(panel);
const q = function (sel) { return panel.querySelector(sel); };
q('h1').textContent = document.title + (D.plan.solved ? '' : ' (plan not solved: ' + D.plan.reason + ')');
const scrub = q('input[type=range]');
scrub.max = String(timeline.length - 1);
const speeds = [0.25, 0.5, 1, 2, 4, 8, 16];
let speed = 1;
speeds.forEach(function (v) { const o = document.createElement('option'); o.value = String(v); o.textContent = v + 'x'; if (v === 1) o.selected = true; q('select').appendChild(o); });
q('input.top').checked = topView;
q('input.follow').checked = follow;
function updatePanel() {
  const f = timeline[cursor], a = actions[f.action];
  q('.action').textContent = a ? 'action ' + (f.action + 1) + ' of ' + actions.length + ': ' + a.label + '  (actions[' + f.action + '])' : 'start (the plan has no actions)';
  q('.config').textContent = a ? (a.route ? 'step ' : 'configuration ') + (f.config + 1) + ' of ' + a.count + ' \u00b7 frame ' + (cursor + 1) + ' of ' + timeline.length : '';
  scrub.value = String(cursor);
  q('button[data-do=play]').textContent = playing ? 'pause' : 'play';
  q('.error').textContent = errors.length ? 'errors: ' + errors.join('\n') : '';
}

// ---- moving through the plan --------------------------------------------------------------------
let playing = false, dirty = true;
function show(frame, u) {
  cursor = Math.max(0, Math.min(timeline.length - 1, frame));
  phase = u || 0;
  shown = pose(cursor, phase);
  followRobot(shown);
  applyToScene(shown);
  writeState(shown);
  updatePanel();
  dirty = true;
}
function writeHash() {
  const f = timeline[cursor];
  const extra = location.hash.replace(/^#/, '').split('&').filter(function (s) { return s && !/^(action|config)=/.test(s); });
  const h = '#action=' + f.action + '&config=' + f.config + (extra.length ? '&' + extra.join('&') : '');
  if (history.replaceState) history.replaceState(null, '', h);
}
function go(frame) { playing = false; show(frame, 0); writeHash(); }
function actionStart(ai) { return ai < 0 ? 0 : actions[ai].firstFrame; }
const commands = {
  first: function () { go(0); },
  last: function () { go(timeline.length - 1); },
  prevConfig: function () { go(cursor - 1); },
  nextConfig: function () { go(cursor + 1); },
  prevAction: function () {
    const ai = timeline[cursor].action, start = actionStart(ai);
    go(cursor > start || ai <= 0 ? start : actionStart(ai - 1));
  },
  nextAction: function () {
    const ai = timeline[cursor].action;
    go(ai + 1 < actions.length ? actionStart(ai + 1) : timeline.length - 1);
  },
  play: function () {
    if (!playing && cursor >= timeline.length - 1) show(0, 0);
    playing = !playing; last = null; updatePanel();
  }
};
panel.addEventListener('click', function (e) {
  const b = e.target.closest('button');
  if (b && commands[b.dataset.do]) commands[b.dataset.do]();
});
scrub.addEventListener('input', function () { go(Number(scrub.value)); });
q('select').addEventListener('change', function () { speed = Number(q('select').value); });
q('input.top').addEventListener('change', function () { topView = q('input.top').checked; dirty = true; });
function setFollow(on) { follow = on; q('input.follow').checked = on; resetOrbit(); dirty = true; }
q('input.follow').addEventListener('change', function () { setFollow(q('input.follow').checked); });
function setSpeed(step) {
  const i = Math.max(0, Math.min(speeds.length - 1, speeds.indexOf(speed) + step));
  speed = speeds[i]; q('select').value = String(speed);
}
window.addEventListener('keydown', function (e) {
  if (e.target && e.target.tagName === 'INPUT' && e.target.type !== 'checkbox' && e.key !== ' ') return;
  const k = e.key;
  if (k === ' ') commands.play();
  else if (k === 'ArrowRight') commands.nextConfig();
  else if (k === 'ArrowLeft') commands.prevConfig();
  else if (k === 'PageDown' || k === 'n' || k === 'ArrowDown') commands.nextAction();
  else if (k === 'PageUp' || k === 'p' || k === 'ArrowUp') commands.prevAction();
  else if (k === 'Home') commands.first();
  else if (k === 'End') commands.last();
  else if (k === '+' || k === '=') setSpeed(1);
  else if (k === '-') setSpeed(-1);
  else if (k === 't') { topView = !topView; q('input.top').checked = topView; dirty = true; }
  else if (k === 'r') { resetOrbit(); dirty = true; }
  else if (k === 'f') setFollow(!follow);
  else return;
  e.preventDefault();
});
window.addEventListener('hashchange', function () {
  const h = readParams();
  if (h.action !== undefined) go(frameOf(h.action, h.config));
});
function frameOf(actionText, configText) {
  const ai = Math.max(-1, Math.min(actions.length - 1, Math.floor(Number(actionText))));
  if (!(ai >= 0)) return 0;
  const a = actions[ai];
  const k = Math.max(0, Math.min(a.count - 1, Math.floor(Number(configText || 0)) || 0));
  return a.firstFrame + k;
}

// Orbit controls.
let drag = null;
container.addEventListener('contextmenu', function (e) { e.preventDefault(); });
container.addEventListener('mousedown', function (e) { drag = { x: e.clientX, y: e.clientY, pan: e.button !== 0 || e.shiftKey }; });
window.addEventListener('mouseup', function () { drag = null; });
window.addEventListener('mousemove', function (e) {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  drag.x = e.clientX; drag.y = e.clientY;
  if (topView) return;
  if (drag.pan) {
    if (follow) { follow = false; q('input.follow').checked = false; }
    const s = orbit.radius / height() * 1.0, c = Math.cos(orbit.azimuth), n = Math.sin(orbit.azimuth);
    orbit.target[0] += s * (dx * n + dy * c * Math.sin(orbit.elevation));
    orbit.target[1] += s * (-dx * c + dy * n * Math.sin(orbit.elevation));
    orbit.target[2] += s * dy * Math.cos(orbit.elevation);
  } else {
    orbit.azimuth -= dx * 0.008;
    orbit.elevation = Math.max(-0.1, Math.min(1.55, orbit.elevation + dy * 0.008));
  }
  dirty = true;
});
container.addEventListener('wheel', function (e) {
  e.preventDefault();
  orbit.radius = Math.max(0.5, Math.min(60, orbit.radius * Math.exp(e.deltaY * 0.001)));
  dirty = true;
}, { passive: false });
window.addEventListener('resize', function () { if (renderer) renderer.setSize(width(), height()); dirty = true; });

// Playback.
let last = null;
function tick(now) {
  if (playing) {
    if (last !== null) {
      let dt = Math.min(0.25, (now - last) / 1000) * speed;
      let f = cursor, u = phase;
      while (dt > 0) {
        const fr = timeline[f], sec = frameSeconds(actions[fr.action], fr.config);
        const left = (1 - u) * sec;
        if (dt < left) { u += dt / sec; dt = 0; }
        else { dt -= left; f += 1; u = 0; if (f >= timeline.length - 1) { f = timeline.length - 1; playing = false; break; } }
      }
      show(f, u);
      if (!playing) writeHash();
    }
    last = now;
  } else last = null;
  if (dirty) { render(); dirty = false; }
  requestAnimationFrame(tick);
}

// Frame time: forward kinematics, scene update and a finished render (readPixels waits for the GPU)
// per frame, over `n` frames spread evenly over the whole plan; the median in milliseconds.
function median(v) {
  if (!v.length) return null;
  const s = v.slice().sort(function (a, b) { return a - b; }), m = s.length >> 1;
  return round(s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2, 3);
}
function measureFrames(n) {
  if (!renderer) return;
  const gl = renderer.getContext(), px = new Uint8Array(4), total = [], kin = [], draw = [];
  const count = Math.min(n, timeline.length);
  renderer.render(view3d.scene, camera());  // (shaders compile on the first render: not a frame)
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
  for (let i = 0; i < count; ++i) {
    const frame = count > 1 ? Math.round(i * (timeline.length - 1) / (count - 1)) : 0;
    const t0 = performance.now();
    const p = pose(frame, 0);
    followRobot(p);
    applyToScene(p);
    const t1 = performance.now();
    renderer.render(view3d.scene, camera());
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const t2 = performance.now();
    total.push(t2 - t0); kin.push(t1 - t0); draw.push(t2 - t1);
  }
  frameTimes.median = median(total);
  frameTimes.kinematics = median(kin);
  frameTimes.render = median(draw);
  frameTimes.frames = total.length;
}

// ---- start ----------------------------------------------------------------------------------------
document.title = document.title || 'htamp replay';
if (typeof THREE === 'undefined') window.htampRecordError('three.js did not load');
else if (!hasWebGL()) window.htampRecordError('WebGL is not available: the replay cannot be drawn');
else {
  try {
    antialias = params.aa === '1' || (params.aa !== '0' && !softwareRenderer());
    renderer = new THREE.WebGLRenderer({ antialias: antialias, preserveDrawingBuffer: true });
    renderer.setPixelRatio(1);
    renderer.setSize(width(), height());
    container.appendChild(renderer.domElement);
    view3d = buildScene();
  } catch (e) {
    renderer = null; view3d = null;
    window.htampRecordError('renderer: ' + (e && e.message ? e.message : e));
  }
}
const bench = params.bench === undefined ? 0 : (params.bench === '1' || params.bench === 'all' ? timeline.length : Number(params.bench) || 0);
measureFrames(bench > 0 ? bench : 24);
show(params.action !== undefined ? frameOf(params.action, params.config) : 0, 0);
render();
dirty = false;
if (params.play === '1' || (params.action === undefined && params.play !== '0')) playing = true;
requestAnimationFrame(tick);
})();
)htamp_page";

}  // namespace htamp::io::detail
