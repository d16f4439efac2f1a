// skillseq episode replay viewer. Reads the episode JSON embedded in the page
// (<script id="episode-data" type="application/json">) and replays it with
// three.js. Format: "skillseq-episode" version 2 (README.md, "Viewing episodes").
//
// URL parameters (query or fragment, e.g. episode.html?t=2.5 or #t=2.5):
//   t=SECONDS        start paused at that simulated time
//   speed=X          playback speed (default 1)
//   cam=px,py,pz,tx,ty,tz   camera position and orbit target, world frame [m]
//   fov=DEG          vertical field of view (default 45)
//   ui=0             hide the panels (clean renders)
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const DEFAULT_CAMERA = [-0.5, -2.1, 1.5, 0.45, -0.42, -0.28];
const BACKGROUND = 0xdfe6ee;
const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];

const STYLE = `
html, body { margin: 0; height: 100%; overflow: hidden; background: #dfe6ee;
  font: 13px/1.3 system-ui, -apple-system, "Segoe UI", sans-serif; color: #1d2430; }
#view { position: fixed; inset: 0; display: block; }
#hud { position: fixed; left: 8px; top: 8px; max-width: 300px; padding: 6px 9px;
  background: rgba(255,255,255,0.82); border-radius: 6px; pointer-events: none; }
#hud .title { font-weight: 600; }
#hud .skill { margin-top: 3px; }
#panel { position: fixed; left: 0; right: 0; bottom: 0; padding: 6px 10px 8px;
  background: rgba(250,251,253,0.92); border-top: 1px solid #c4ccd6; }
#controls { display: flex; align-items: center; gap: 8px; }
#controls button { width: 64px; }
#scrub { flex: 1; }
#time { font-variant-numeric: tabular-nums; min-width: 110px; text-align: right; }
#timeline { position: relative; height: 26px; margin-top: 6px; background: #e9edf2;
  border-radius: 4px; overflow: hidden; }
#timeline .bar { position: absolute; top: 2px; bottom: 2px; border-radius: 3px; cursor: pointer;
  color: #fff; font-size: 11px; line-height: 22px; padding: 0 4px; overflow: hidden;
  white-space: nowrap; text-overflow: ellipsis; box-sizing: border-box;
  border: 1px solid rgba(0,0,0,0.25); }
#timeline .bar.current { outline: 2px solid #1d2430; outline-offset: -2px; }
#timeline .cursor { position: absolute; top: 0; bottom: 0; width: 2px; background: #d0021b;
  pointer-events: none; }
body.noui #hud, body.noui #panel { display: none; }
`;

function params() {
  const out = new URLSearchParams(window.location.search);
  const hash = window.location.hash.replace(/^#/, '');
  for (const [k, v] of new URLSearchParams(hash)) out.set(k, v);
  return out;
}

function numberList(text, n) {
  if (!text) return null;
  const v = text.split(',').map(Number);
  return v.length === n && v.every(Number.isFinite) ? v : null;
}

function setPose(obj, p) {
  obj.position.set(p[0], p[1], p[2]);
  obj.quaternion.set(p[4], p[5], p[6], p[3]);  // file order w, x, y, z
}

const qa = new THREE.Quaternion();
const qb = new THREE.Quaternion();
function lerpPose(obj, a, b, s) {
  obj.position.set(a[0] + (b[0] - a[0]) * s, a[1] + (b[1] - a[1]) * s, a[2] + (b[2] - a[2]) * s);
  qa.set(a[4], a[5], a[6], a[3]);
  qb.set(b[4], b[5], b[6], b[3]);
  obj.quaternion.slerpQuaternions(qa, qb, s);
}

// A primitive as a mesh in its body frame; cylinders and capsules run along local z.
function shapeMesh(shape, material) {
  const [a, b, c] = shape.size;
  let geometry;
  switch (shape.type) {
    case 'box': geometry = new THREE.BoxGeometry(a, b, c); break;
    case 'cylinder': geometry = new THREE.CylinderGeometry(a, a, b, 32).rotateX(Math.PI / 2); break;
    case 'capsule': geometry = new THREE.CapsuleGeometry(a, b, 6, 24).rotateX(Math.PI / 2); break;
    case 'sphere': geometry = new THREE.SphereGeometry(a, 32, 16); break;
    default: throw new Error(`unknown shape type '${shape.type}'`);
  }
  const mesh = new THREE.Mesh(geometry, material);
  setPose(mesh, shape.pose);
  mesh.castShadow = true;
  mesh.receiveShadow = true;
  return mesh;
}

function material(rgba) {
  const color = new THREE.Color().setRGB(rgba[0], rgba[1], rgba[2], THREE.SRGBColorSpace);
  return new THREE.MeshStandardMaterial({
    color, roughness: 0.65, metalness: 0.05,
    transparent: rgba[3] < 1, opacity: rgba[3],
  });
}

function statusColour(status) {
  if (status === 'succeeded' || status === 'completed') return '#2e9e57';
  if (status === 'unfinished') return '#8a94a3';
  if (/fail|diverged|error/.test(status)) return '#d0453a';
  return '#d99a1e';
}

function fmt(v, digits = 3) {
  return Number.isFinite(v) ? v.toFixed(digits) : '-';
}

function el(tag, attrs = {}, parent = null) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'text') e.textContent = v;
    else e.setAttribute(k, v);
  }
  if (parent) parent.appendChild(e);
  return e;
}

function main() {
  const dataNode = document.getElementById('episode-data');
  if (!dataNode) throw new Error('no episode data in the page');
  const ep = JSON.parse(dataNode.textContent);
  if (ep.format !== 'skillseq-episode' || ep.version !== 2) {
    throw new Error(`not a skillseq-episode v2 file (format ${ep.format}, version ${ep.version})`);
  }
  const frames = ep.frames;
  if (!frames.length) throw new Error('the episode has no frames');
  const times = frames.map((f) => f.t);
  const t0 = times[0];
  const t1 = times[times.length - 1];
  const skills = ep.skills || [];
  const meta = ep.meta || {};
  const q = params();

  el('style', { text: STYLE }, document.head);
  document.title = `skillseq episode: ${meta.policy ?? 'policy'} seed ${meta.seed ?? '?'}`;
  if (q.get('ui') === '0') document.body.classList.add('noui');

  // Renderer, scene, camera.
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(window.innerWidth, window.innerHeight);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFShadowMap;
  renderer.domElement.id = 'view';
  document.body.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  const cam = numberList(q.get('cam'), 6) ?? DEFAULT_CAMERA;
  const fov = Number(q.get('fov')) || 45;
  const camera = new THREE.PerspectiveCamera(fov, window.innerWidth / window.innerHeight, 0.02, 50);
  camera.up.set(0, 0, 1);  // the world frame is z-up
  camera.position.set(cam[0], cam[1], cam[2]);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(cam[3], cam[4], cam[5]);
  controls.enableDamping = false;
  controls.update();

  scene.add(new THREE.HemisphereLight(0xf4f7ff, 0x6b6256, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(1.6, -1.2, 2.6);
  sun.target.position.set(0.5, -0.35, -0.2);
  sun.castShadow = true;
  sun.shadow.mapSize.set(2048, 2048);
  Object.assign(sun.shadow.camera, { left: -1.6, right: 1.6, top: 1.6, bottom: -1.6, near: 0.5, far: 7 });
  sun.shadow.bias = -0.0005;
  scene.add(sun, sun.target);

  // Floor and grid (the grid is in three's xz plane: turn it into xy).
  const floorZ = Number.isFinite(meta.floor_z) ? meta.floor_z : -0.93;
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(12, 12),
    new THREE.MeshStandardMaterial({ color: 0xb9bec4, roughness: 0.95 }));
  floor.position.z = floorZ;
  floor.receiveShadow = true;
  scene.add(floor);
  const grid = new THREE.GridHelper(12, 48, 0x7d848c, 0x9aa1a8);
  grid.rotation.x = Math.PI / 2;
  grid.position.z = floorZ + 0.001;
  scene.add(grid);

  // Geometry: one group per entry, posed per frame by its body.
  const links = [];   // [group, link index]
  // One group per drawer and per block (geometry[].index), posed by
  // frames[].drawers[index] and frames[].blocks[index].
  const drawerGroups = [];
  const blockGroups = [];
  const bodyGroup = (list, index) => {
    while (list.length <= index) {
      const g = new THREE.Group();
      list.push(g);
      scene.add(g);
    }
    return list[index];
  };
  let tableTop = -0.155;
  for (const g of ep.geometry) {
    const mat = material(g.rgba);
    const group = new THREE.Group();
    group.name = g.name;
    for (const s of g.shapes) group.add(shapeMesh(s, mat));
    if (g.body === 'link') {
      links.push([group, g.link]);
      scene.add(group);
    } else if (g.body === 'drawer') {
      bodyGroup(drawerGroups, g.index).add(group);
    } else if (g.body === 'block') {
      bodyGroup(blockGroups, g.index).add(group);
    } else {
      scene.add(group);
    }
    if (g.name === 'table' && g.shapes.length) {
      const s = g.shapes[0];
      tableTop = s.pose[2] + s.size[2] / 2;
    }
  }

  // The current skill's (x, y) target: a ring on the table top.
  const marker = new THREE.Group();
  const ring = new THREE.Mesh(new THREE.RingGeometry(0.028, 0.04, 40),
    new THREE.MeshBasicMaterial({ color: 0xe0218a, side: THREE.DoubleSide }));
  const dot = new THREE.Mesh(new THREE.CircleGeometry(0.007, 20),
    new THREE.MeshBasicMaterial({ color: 0xe0218a, side: THREE.DoubleSide }));
  marker.add(ring, dot);
  marker.visible = false;
  scene.add(marker);

  // UI.
  const hud = el('div', { id: 'hud' }, document.body);
  el('div', { class: 'title', text: `${meta.policy ?? 'episode'} · seed ${meta.seed ?? '?'} · ${fmt(t1 - t0, 2)} s` }, hud);
  const hudSkill = el('div', { class: 'skill' }, hud);
  const hudOutcome = el('div', {}, hud);
  const hudState = el('div', {}, hud);
  const panel = el('div', { id: 'panel' }, document.body);
  const controlsRow = el('div', { id: 'controls' }, panel);
  const playButton = el('button', { id: 'play', type: 'button', text: 'Play' }, controlsRow);
  const scrub = el('input', { id: 'scrub', type: 'range', min: String(t0), max: String(t1), step: '0.001', value: String(t0) }, controlsRow);
  const timeLabel = el('span', { id: 'time' }, controlsRow);
  const speedSelect = el('select', { id: 'speed', title: 'playback speed' }, controlsRow);
  for (const s of SPEEDS) el('option', { value: String(s), text: `${s}×` }, speedSelect);
  const timeline = el('div', { id: 'timeline' }, panel);
  const span = Math.max(t1 - t0, 1e-9);
  const bars = skills.map((k, i) => {
    const bar = el('div', { class: 'bar', title: `${k.name}: reward ${fmt(k.reward, 3)}, stage ${k.stage}, ${k.status}${k.reason ? ` (${k.reason})` : ''}` }, timeline);
    bar.style.left = `${(100 * (k.t_start - t0)) / span}%`;
    bar.style.width = `${Math.max(0.3, (100 * (k.t_end - k.t_start)) / span)}%`;
    bar.style.background = statusColour(k.status);
    bar.textContent = `${k.name} ${fmt(k.reward, 2)}`;
    bar.addEventListener('click', () => { seek(k.t_start + 1e-6); });
    bar.dataset.index = String(i);
    return bar;
  });
  const cursor = el('div', { class: 'cursor' }, timeline);

  // Playback state.
  const startParam = Number(q.get('t'));
  const hasStart = q.has('t') && Number.isFinite(startParam);
  let t = hasStart ? Math.min(Math.max(startParam, t0), t1) : t0;
  let playing = !hasStart;
  let speed = Number(q.get('speed')) || 1;
  if (!SPEEDS.includes(speed)) el('option', { value: String(speed), text: `${speed}×` }, speedSelect);
  speedSelect.value = String(speed);

  function frameIndex(time) {  // last frame with frames[i].t <= time
    let lo = 0;
    let hi = times.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (times[mid] <= time) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  function currentSkill(time) {
    for (let i = skills.length - 1; i >= 0; --i) {
      if (skills[i].t_start <= time + 1e-9) return i;
    }
    return -1;
  }

  let lastSkill = -2;
  function apply(time) {
    const i = frameIndex(time);
    const j = Math.min(i + 1, frames.length - 1);
    const a = frames[i];
    const b = frames[j];
    const s = j > i ? Math.min(Math.max((time - a.t) / (b.t - a.t), 0), 1) : 0;
    for (const [group, link] of links) lerpPose(group, a.links[link], b.links[link], s);
    drawerGroups.forEach((group, d) => lerpPose(group, a.drawers[d], b.drawers[d], s));
    blockGroups.forEach((group, d) => lerpPose(group, a.blocks[d], b.blocks[d], s));

    const k = currentSkill(time);
    if (k !== lastSkill) {
      bars.forEach((bar, n) => bar.classList.toggle('current', n === k));
      lastSkill = k;
    }
    if (k >= 0) {
      const sk = skills[k];
      marker.visible = true;
      marker.position.set(sk.x, sk.y, tableTop + 0.002);
      hudSkill.textContent = `${k + 1}/${skills.length} ${sk.name} → (${fmt(sk.x)}, ${fmt(sk.y)})`;
      hudOutcome.textContent = `reward ${fmt(sk.reward, 2)} · stage ${sk.stage} · ${sk.status}${sk.reason ? `: ${sk.reason}` : ''}`;
    } else {
      marker.visible = false;
      hudSkill.textContent = 'no skill';
      hudOutcome.textContent = '';
    }
    const f = s < 0.5 ? a : b;
    // A task without drawers (stack_blocks) has no opening to show.
    const openings = f.drawer_openings.map((o) => fmt(o * 1000, 0)).join(' / ');
    const drawers = f.drawer_openings.length ? `drawer ${openings} mm · ` : '';
    hudState.textContent = `${drawers}gripper ${fmt(f.gripper_opening * 1000, 0)} mm · stage ${f.stage}`;
    timeLabel.textContent = `${fmt(time, 2)} / ${fmt(t1, 2)} s`;
    scrub.value = String(time);
    cursor.style.left = `${(100 * (time - t0)) / span}%`;
    document.body.dataset.t = time.toFixed(4);
    document.body.dataset.frame = String(i);
  }

  function seek(time) {
    t = Math.min(Math.max(time, t0), t1);
    apply(t);
  }
  function setPlaying(p) {
    playing = p;
    if (playing && t >= t1) t = t0;
    playButton.textContent = playing ? 'Pause' : 'Play';
  }

  playButton.addEventListener('click', () => setPlaying(!playing));
  scrub.addEventListener('input', () => { setPlaying(false); seek(Number(scrub.value)); });
  speedSelect.addEventListener('change', () => { speed = Number(speedSelect.value); });
  window.addEventListener('keydown', (e) => {
    if (e.target instanceof HTMLSelectElement) return;
    if (e.code === 'Space') { e.preventDefault(); setPlaying(!playing); }
    if (e.code === 'ArrowRight') { setPlaying(false); seek(times[Math.min(frameIndex(t) + 1, times.length - 1)]); }
    if (e.code === 'ArrowLeft') {
      setPlaying(false);
      const i = frameIndex(t);
      seek(times[times[i] < t - 1e-9 ? i : Math.max(i - 1, 0)]);
    }
  });
  window.addEventListener('hashchange', () => {
    const h = new URLSearchParams(window.location.hash.replace(/^#/, ''));
    const v = Number(h.get('t'));
    if (h.has('t') && Number.isFinite(v)) { setPlaying(false); seek(v); }
  });
  window.addEventListener('resize', () => {
    camera.aspect = window.innerWidth / window.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(window.innerWidth, window.innerHeight);
  });

  setPlaying(playing);
  seek(t);
  let last = performance.now();
  renderer.setAnimationLoop((now) => {
    const dt = Math.min((now - last) / 1000, 0.25);  // slow (software) renderers still play in real time
    last = now;
    if (playing) {
      t += dt * speed;
      if (t >= t1) { t = t1; setPlaying(false); }
      apply(t);
    }
    controls.update();
    renderer.render(scene, camera);
  });
  renderer.render(scene, camera);
  document.body.dataset.ready = '1';
}

try {
  main();
} catch (err) {
  const pre = document.createElement('pre');
  pre.id = 'viewer-error';
  pre.style.cssText = 'color:#b00;padding:16px;white-space:pre-wrap';
  pre.textContent = `skillseq viewer: ${err && err.message ? err.message : err}`;
  document.body.appendChild(pre);
  throw err;
}
