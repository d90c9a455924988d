// The page of `mvdc view` (docs/viewer.md): a 3-D replay of a run's cases beside linked time plots.
// It reads the run from the JSON in <script id="mvdc-data"> (written by the mvdc command): per case
// the trace.csv text, how its columns map to the world frame, the arm's points per row, the
// environment's objects and the case's events. Units are SI (m, N, s); the scene is the world frame
// with z up. Once drawn it writes the self-check (#mvdc-selfcheck) that tests compare with the trace.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import uPlot from 'uplot';
import URDFLoader from 'urdf-loader';
import 'uplot/dist/uPlot.min.css';
import './viewer.css';

const CASE_COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#bcbd22'];
const ARM_COLOR = 0xe07b00;      // the arm's links and joints (the screenshot test looks for its hue)
const FORCE_SCALE = 0.005;       // m of arrow per N
const ARROWS = [                 // trace column prefix, colour, label
  ['f_ext', 0xd62728, 'contact force'],
  ['f_friction', 0x2ca02c, 'friction force'],
  ['f_sensed', 0x1f77b4, 'sensed force'],
];

const data = JSON.parse(document.getElementById('mvdc-data').textContent);

// trace.csv text -> {names, index, rows: Float64Array per column}
function parseCsv(text) {
  const lines = text.split('\n').filter((l) => l.length > 0);
  const names = lines[0].split(',');
  const columns = names.map(() => new Float64Array(lines.length - 1));
  for (let r = 1; r < lines.length; ++r) {
    const cells = lines[r].split(',');
    for (let c = 0; c < names.length; ++c) columns[c][r - 1] = Number(cells[c]);
  }
  const index = new Map(names.map((n, i) => [n, i]));
  return { names, index, columns, rows: lines.length - 1 };
}

// the last row whose time is <= t (0 before the first)
function rowAt(time, t) {
  let lo = 0, hi = time.length - 1;
  if (t <= time[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (time[mid] <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
}

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
const view = document.getElementById('mvdc-scene');
renderer.setPixelRatio(window.devicePixelRatio || 1);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf7f7f7);
scene.add(new THREE.AmbientLight(0xffffff, 0.7));
const sun = new THREE.DirectionalLight(0xffffff, 0.8);
sun.position.set(1, -2, 3);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(40, 1, 0.001, 100);
camera.up.set(0, 0, 1);
const controls = new OrbitControls(camera, renderer.domElement);

const bounds = new THREE.Box3();
const toVec = (a) => new THREE.Vector3(a[0], a[1], a[2]);

// the environment's objects (world frame); a plane is drawn as a square around the arm
function addObject(o, group) {
  const material = new THREE.MeshLambertMaterial({ color: 0x9aa5b1, transparent: true, opacity: 0.55 });
  let mesh;
  if (o.type === 'box') {
    mesh = new THREE.Mesh(new THREE.BoxGeometry(2 * o.half_extents[0], 2 * o.half_extents[1], 2 * o.half_extents[2]),
                          material);
    const r = o.rotation;  // rows of R (box axes in the world as columns)
    mesh.setRotationFromMatrix(new THREE.Matrix4().set(r[0][0], r[0][1], r[0][2], 0, r[1][0], r[1][1], r[1][2], 0,
                                                       r[2][0], r[2][1], r[2][2], 0, 0, 0, 0, 1));
    mesh.position.copy(toVec(o.center));
  } else if (o.type === 'sphere') {
    mesh = new THREE.Mesh(new THREE.SphereGeometry(o.radius, 32, 16), material);
    mesh.position.copy(toVec(o.center));
  } else if (o.type === 'cylinder') {
    mesh = new THREE.Mesh(new THREE.CylinderGeometry(o.radius, o.radius, o.length, 32), material);
    mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), toVec(o.axis).normalize());
    mesh.position.copy(toVec(o.center));
  } else if (o.type === 'plane') {
    mesh = new THREE.Mesh(new THREE.PlaneGeometry(1.5, 1.5), material);
    mesh.material.side = THREE.DoubleSide;
    const n = toVec(o.normal).normalize();
    mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
    mesh.position.copy(n.clone().multiplyScalar(o.offset));
  }
  if (!mesh) return null;
  group.add(mesh);
  if (o.type !== 'plane') bounds.expandByObject(mesh);
  return mesh;
}

// A URDF arm (c.urdf, written by the mvdc command): the robot parsed from the embedded URDF text
// by urdf-loader, placed so that the chain's base link is at base_position (world, m), and
// pose(r) setting the chain's joints to q (the trace's q.1.. columns) at row r. Returns
// {robot, pose, linkPositions(names), skipped (mesh files not drawn)}.
function loadUrdf(spec, material, q) {
  const loader = new URDFLoader();
  loader.parseVisual = true;
  loader.parseCollision = true;
  const skipped = [];
  loader.loadMeshCb = (path, manager, meshMaterial, done) => {  // no files: the page opens offline
    skipped.push(path);
    done(null);
  };
  const robot = loader.parse(spec.text);
  for (const link of Object.values(robot.links)) {
    const parts = link.children.filter((o) => o.isURDFVisual || o.isURDFCollider);
    const seen = parts.some((o) => o.isURDFVisual && o.children.length > 0);
    for (const o of parts) o.visible = seen ? o.isURDFVisual : o.isURDFCollider;
  }
  robot.traverse((o) => {
    if (o.isMesh) o.material = material;
  });
  for (const j of Object.values(robot.joints)) j.ignoreLimits = true;  // drawn as traced
  robot.updateMatrixWorld(true);
  const baseInRobot = robot.links[spec.base_link].matrixWorld.clone().invert();
  robot.matrixAutoUpdate = false;
  robot.matrix.makeTranslation(...spec.base_position).multiply(baseInRobot);
  const pose = (r) => {
    spec.joints.forEach((name, j) => robot.joints[name].setJointValue(q[j][r]));
    robot.updateMatrixWorld(true);
  };
  const linkPositions = (names) => Object.fromEntries(names.map((n) => {
    const p = new THREE.Vector3().setFromMatrixPosition(robot.links[n].matrixWorld);
    return [n, [p.x, p.y, p.z]];
  }));
  return { robot, pose, linkPositions, skipped };
}

// One case: its parsed trace and its drawn things.
const cases = data.cases.map((c, k) => {
  const trace = parseCsv(c.csv);
  const color = new THREE.Color(CASE_COLORS[k % CASE_COLORS.length]);
  const column = (name) => (trace.index.has(name) ? trace.columns[trace.index.get(name)] : null);
  // world position of a task vector column prefix at row r (S v_task, see task_frame in the docs)
  const worldAxes = c.world_axis;  // world component (0 x, 1 y, 2 z) of each task axis, -1: none
  const vectorColumns = (prefix) => c.axes.map((a) => column(`${prefix}.${a}`));
  const toWorld = (cols, r, out) => {
    out.set(0, 0, 0);
    if (cols.some((col) => !col)) return false;
    for (let i = 0; i < c.axes.length; ++i) {
      for (let j = 0; j < c.axes.length; ++j) {
        const w = worldAxes[i];
        if (w < 0) continue;
        out.setComponent(w, out.getComponent(w) + c.task_to_world[i][j] * cols[j][r]);
      }
    }
    return true;
  };
  // the tool: the world columns themselves (exact), the components off the task axes constant
  const toolColumns = [0, 1, 2].map((w) => {
    const i = worldAxes.indexOf(w);
    return i < 0 ? null : column(`${c.tool_prefix}.${c.axes[i]}`);
  });
  const group = new THREE.Group();
  scene.add(group);
  const objects = new Map(c.objects.map((o) => [o.name, { spec: o, mesh: addObject(o, group) }]));
  const tool = new THREE.Mesh(new THREE.SphereGeometry(Math.max(c.tool_radius, 0.004), 24, 12),
                              new THREE.MeshBasicMaterial({ color }));
  group.add(tool);
  // a disc tool (robot.tool): a pad of its radius at the tool point, its axis the tool frame's z,
  // turned by the traced orientation.* (level, axis up, without them)
  const orientation = ['w', 'x', 'y', 'z'].map((q) => column(`orientation.${q}`));
  const disc = c.tool_disc > 0
    ? new THREE.Mesh(new THREE.CylinderGeometry(c.tool_disc, c.tool_disc, 0.004, 48),
                     new THREE.MeshLambertMaterial({ color, emissive: color, emissiveIntensity: 0.3 }))
    : null;
  const padAxis = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);  // y to z
  if (disc) {
    disc.quaternion.copy(padAxis);
    group.add(disc);
  }
  // the tool path and the path of the source node (the reference)
  const path = [];
  for (let r = 0; r < trace.rows; ++r) {
    path.push(new THREE.Vector3(...toolColumns.map((col, w) => (col ? col[r] : c.tool_offset[w]))));
  }
  group.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(path), new THREE.LineBasicMaterial({ color })));
  path.forEach((p) => bounds.expandByPoint(p));
  // the planar arm: base, elbow and tool per row, drawn as cylinders between spheres
  const armMaterial = new THREE.MeshLambertMaterial({ color: ARM_COLOR, emissive: ARM_COLOR, emissiveIntensity: 0.45 });
  const arm = [];
  const points = c.arm.points_per_row;
  for (let i = 0; i + 1 < points; ++i) {
    const link = new THREE.Mesh(new THREE.CylinderGeometry(0.012, 0.012, 1, 12), armMaterial);
    group.add(link);
    arm.push(link);
  }
  const joints = [];
  for (let i = 0; i + 1 < points; ++i) {
    const j = new THREE.Mesh(new THREE.SphereGeometry(0.02, 16, 8), armMaterial);
    group.add(j);
    joints.push(j);
  }
  const armPoint = (r, i) => {
    const o = 3 * (r * points + i);
    return new THREE.Vector3(c.arm.data[o], c.arm.data[o + 1], c.arm.data[o + 2]);
  };
  if (points > 0) for (let i = 0; i < points; ++i) bounds.expandByPoint(armPoint(0, i));
  // a URDF arm: its links' visual primitives, or their collision primitives where a link has no
  // visual one (the Panda's URDF is collision-only), posed by the traced q.*; meshes are not drawn
  const urdf = c.urdf ? loadUrdf(c.urdf, armMaterial, c.urdf.joints.map((_, j) => column(`q.${j + 1}`))) : null;
  if (urdf) {
    group.add(urdf.robot);
    urdf.pose(0);
    bounds.expandByObject(urdf.robot);
  }
  // force arrows at the tool
  const arrows = ARROWS.map(([prefix, arrowColor]) => {
    const cols = vectorColumns(prefix);
    if (cols.some((col) => !col)) return null;
    const a = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.01, arrowColor);
    group.add(a);
    return { cols, arrow: a };
  });
  // a marker for each virtual object's position (node columns)
  const markers = c.nodes.map((name) => {
    const cols = vectorColumns(name);
    if (cols.some((col) => !col)) return null;
    const m = new THREE.Mesh(new THREE.OctahedronGeometry(0.008), new THREE.MeshLambertMaterial({ color }));
    group.add(m);
    return { cols, mesh: m };
  }).filter((m) => m);

  const scratch = new THREE.Vector3();
  function show(t) {
    const r = rowAt(trace.columns[0], t);
    tool.position.set(...toolColumns.map((col, w) => (col ? col[r] : c.tool_offset[w])));
    if (disc) {
      disc.position.copy(tool.position);
      if (orientation.every((col) => col)) {
        const [w, x, y, z] = orientation.map((col) => col[r]);
        disc.quaternion.set(x, y, z, w).multiply(padAxis);
      }
    }
    for (let i = 0; i + 1 < points; ++i) {
      const a = armPoint(r, i), b = armPoint(r, i + 1);
      const d = b.clone().sub(a);
      arm[i].position.copy(a.clone().add(b).multiplyScalar(0.5));
      arm[i].scale.set(1, Math.max(d.length(), 1e-6), 1);
      arm[i].quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.normalize());
      joints[i].position.copy(a);
    }
    if (urdf) urdf.pose(r);
    for (const a of arrows) {
      if (!a) continue;
      toWorld(a.cols, r, scratch);
      const n = scratch.length();
      a.arrow.visible = n > 1e-3;
      if (!a.arrow.visible) continue;
      a.arrow.position.copy(tool.position);
      a.arrow.setDirection(scratch.clone().normalize());
      a.arrow.setLength(n * FORCE_SCALE, Math.min(0.02, 0.3 * n * FORCE_SCALE), Math.min(0.01, 0.15 * n * FORCE_SCALE));
    }
    for (const m of markers) {
      toWorld(m.cols, r, scratch);
      m.mesh.position.copy(scratch);
      // off the task axes the marker sits in the tool's plane
      for (let w = 0; w < 3; ++w) if (!worldAxes.includes(w)) m.mesh.position.setComponent(w, c.tool_offset[w]);
    }
    // objects removed or inserted by events
    for (const [name, o] of objects) {
      if (!o.mesh) continue;
      let present = o.spec.present;
      for (const e of c.events) {
        if (e.object === name && e.time <= t) present = e.action === 'insert';
      }
      o.mesh.visible = present;
    }
    return r;
  }
  return { spec: c, trace, color: CASE_COLORS[k % CASE_COLORS.length], group, tool, disc, show, column, urdf };
});

// camera: looking along +y at the scene (the planar arm's plane is x-z)
const center = bounds.getCenter(new THREE.Vector3());
const size = bounds.getSize(new THREE.Vector3()).length() || 1;
camera.position.set(center.x + 0.35 * size, center.y - 1.6 * size, center.z + 0.35 * size);
controls.target.copy(center);
controls.update();

// controls: play/pause, speed, time slider, case toggles
const tEnd = Math.max(...cases.map((c) => c.trace.columns[0][c.trace.rows - 1]));
const tStart = Math.min(...cases.map((c) => c.trace.columns[0][0]));
const slider = document.getElementById('mvdc-time');
slider.min = tStart;
slider.max = tEnd;
slider.step = 'any';
slider.value = tStart;
const timeLabel = document.getElementById('mvdc-time-label');
const playButton = document.getElementById('mvdc-play');
const speedSelect = document.getElementById('mvdc-speed');
let now = tStart;
let playing = false;
let lastFrame = 0;
const plots = [];

function setTime(t) {
  now = Math.min(Math.max(t, tStart), tEnd);
  slider.value = now;
  timeLabel.textContent = `t = ${now.toFixed(3)} s`;
  for (const c of cases) c.show(now);
  for (const p of plots) p.redraw(false, false);
  renderer.render(scene, camera);
}
slider.addEventListener('input', () => setTime(Number(slider.value)));
playButton.addEventListener('click', () => {
  playing = !playing;
  playButton.textContent = playing ? 'pause' : 'play';
  if (playing && now >= tEnd) setTime(tStart);
  lastFrame = performance.now();
});
function tick(ms) {
  if (playing) {
    setTime(now + ((ms - lastFrame) / 1000) * Number(speedSelect.value));
    if (now >= tEnd) playButton.click();
  }
  lastFrame = ms;
  requestAnimationFrame(tick);
}
controls.addEventListener('change', () => renderer.render(scene, camera));

const caseList = document.getElementById('mvdc-cases');
cases.forEach((c) => {
  const label = document.createElement('label');
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.checked = true;
  box.addEventListener('change', () => {
    c.group.visible = box.checked;
    renderer.render(scene, camera);
  });
  label.append(box, ` ${c.spec.name}`);
  label.style.color = c.color;
  caseList.append(label);
});

// events: markers under the slider and on every plot
const events = [];
for (const c of cases) for (const e of c.spec.events) events.push({ ...e, case: c.spec.name });
const eventBar = document.getElementById('mvdc-events');
for (const e of events) {
  const mark = document.createElement('span');
  mark.className = 'mvdc-event';
  mark.style.left = `${(100 * (e.time - tStart)) / (tEnd - tStart || 1)}%`;
  mark.title = `t = ${e.time} s: ${e.label} (${e.case})`;
  mark.addEventListener('click', () => setTime(e.time));
  eventBar.append(mark);
}

// the unit of a trace column by its name (docs/scenarios.md lists the columns)
function unitOf(name) {
  const head = name.split('.')[0];
  if (/^(f_|wrench)/.test(head)) return head === 'wrench' && /\.t/.test(name) ? 'N m' : 'N';
  if (head === 'tau') return 'N m';
  if (head === 'q' || head === 'q_cmd') return 'rad';
  if (head === 'dq' || head === 'dq_cmd') return 'rad/s';
  if (head.startsWith('ee_velocity')) return 'm/s';
  if (head.startsWith('ee') || cases.some((c) => c.spec.nodes.includes(head) && name.split('.').length === 2)) return 'm';
  return '';
}

// linked time plots: one per chosen column, every case that has it overlaid; the cursor is the slider
const plotArea = document.getElementById('mvdc-plots');
function cursorPlugin() {
  return {
    hooks: {
      draw: (u) => {
        const ctx = u.ctx;
        ctx.save();
        const line = (t, style, dash) => {
          const x = u.valToPos(t, 'x', true);
          ctx.strokeStyle = style;
          ctx.setLineDash(dash);
          ctx.beginPath();
          ctx.moveTo(x, u.bbox.top);
          ctx.lineTo(x, u.bbox.top + u.bbox.height);
          ctx.stroke();
        };
        for (const e of events) line(e.time, '#888', [4, 4]);
        line(now, '#000', []);
        ctx.restore();
      },
    },
  };
}
function addPlot(name) {
  const withColumn = cases.filter((c) => c.column(name));
  if (withColumn.length === 0) return;
  // one time base: the first case's; the others sampled at it
  const base = withColumn[0].trace.columns[0];
  const series = [{}];
  const values = [base];
  for (const c of withColumn) {
    const col = c.column(name);
    const time = c.trace.columns[0];
    values.push(Float64Array.from(base, (t) => col[rowAt(time, t)]));
    series.push({ label: c.spec.name, stroke: c.color, width: 1.5 });
  }
  const box = document.createElement('div');
  box.className = 'mvdc-plot';
  const close = document.createElement('button');
  close.textContent = '×';
  close.title = 'remove this plot';
  box.append(close);
  plotArea.append(box);
  const width = Math.max(plotArea.clientWidth - 20, 300);
  const unit = unitOf(name);
  // a task-axis column of a case with a rotated task frame is in that frame, not the world's
  const frame = withColumn.some((c) => c.spec.rotated) && /\.[xyz]$/.test(name) && !name.includes('_world')
    ? ', task frame' : '';
  const title = `${name}${frame}`;
  const u = new uPlot({ title: `${title}${unit ? ` [${unit}]` : ''}`, width, height: 170, series,
                        scales: { x: { time: false } }, plugins: [cursorPlugin()],
                        cursor: { drag: { x: false, y: false } } }, values, box);
  u.over.addEventListener('click', (ev) => setTime(u.posToVal(ev.offsetX, 'x')));
  plots.push(u);
  close.addEventListener('click', () => {
    plots.splice(plots.indexOf(u), 1);
    u.destroy();
    box.remove();
  });
}
const columnSelect = document.getElementById('mvdc-column');
const allColumns = [...new Set(cases.flatMap((c) => c.trace.names.slice(1)))];
for (const n of allColumns) {
  const o = document.createElement('option');
  o.value = n;
  o.textContent = n;
  columnSelect.append(o);
}
columnSelect.addEventListener('change', () => {
  if (columnSelect.value) addPlot(columnSelect.value);
  columnSelect.value = '';
});
for (const n of data.plots) addPlot(n);

function resize() {
  const w = view.clientWidth, h = view.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  renderer.render(scene, camera);
}
window.addEventListener('resize', resize);
document.getElementById('mvdc-title').textContent = data.title;
const notes = cases.filter((c) => c.spec.arm.note).map((c) => `${c.spec.name}: ${c.spec.arm.note}`);
for (const c of cases) {
  if (c.urdf && c.urdf.skipped.length > 0) notes.push(`${c.spec.name}: ${c.urdf.skipped.length} mesh files of the URDF are not drawn`);
}
document.getElementById('mvdc-notes').textContent = notes.join('; ');
resize();

// the self-check: where the page draws the tool at three rows of each case (docs/viewer.md)
const samples = [];
for (const c of cases) {
  const n = c.trace.rows;
  for (const r of [0, n >> 1, n - 1]) {
    const t = c.trace.columns[0][r];
    c.show(t);
    const p = c.tool.position;
    const sample = { case: c.spec.name, t, row: r, tool: [p.x, p.y, p.z] };
    // a disc tool: the world direction of its axis as drawn
    if (c.disc) {
      const a = new THREE.Vector3(0, 1, 0).applyQuaternion(c.disc.quaternion);
      sample.disc_axis = [a.x, a.y, a.z];
    }
    // a URDF arm: the world position of each link frame of the chain as drawn (the mvdc command's
    // forward kinematics of the same row is c.urdf.fk)
    const fk = c.urdf && c.spec.urdf.fk.find((f) => f.row === r);
    if (fk) sample.links = c.urdf.linkPositions(Object.keys(fk.links));
    samples.push(sample);
  }
}
// the page's address may name the time to open at: view.html#t=3.5
const opening = /(?:^#|&)t=([0-9.eE+-]+)/.exec(window.location.hash);
setTime(opening ? Number(opening[1]) : tStart);
const check = document.createElement('pre');
check.id = 'mvdc-selfcheck';
check.hidden = true;
check.textContent = JSON.stringify({ cases: cases.length, frames: cases.map((c) => c.trace.rows), samples });
document.body.append(check);
requestAnimationFrame(tick);
