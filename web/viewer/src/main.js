// The page of `heeltoe view`: the scene (three.js), the controls, the timeline and the plot pane, driven by the
// replay data that heeltoe wrote into the page (docs/viewer.md). window.heeltoe is its API, which the browser test
// (web/viewer/test/browser.mjs) reads.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import { TimeAxis, defaultColumns, eventAt, phaseAt, ticks, valueRange } from './axis.js';
import { Clock, sliderFromSpeed, speedFromSlider } from './clock.js';
import { Replay, nextEventTime, previousEventTime, regionAt } from './replay.js';
import { COM_COLOR, COP_COLOR, MODE, MODE_COLORS, MODE_NAMES, formatTime, frictionColor, phaseColor } from './style.js';

const $ = (id) => document.getElementById(id);

function showError(message) {
  const box = $('error');
  if (box) {
    box.textContent = `This replay cannot be shown: ${message}`;
    box.hidden = false;
  }
  window.heeltoe = { ready: false, error: message };
}

// Text on a sprite (the friction labels).
function labelSprite(text, height) {
  const canvas = document.createElement('canvas');
  const ctx = canvas.getContext('2d');
  const font = '600 44px system-ui, sans-serif';
  ctx.font = font;
  canvas.width = Math.ceil(ctx.measureText(text).width) + 24;
  canvas.height = 64;
  ctx.font = font;
  ctx.fillStyle = 'rgba(255,255,255,0.85)';
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.fillStyle = '#212529';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 12, 33);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false }));
  sprite.scale.set((height * canvas.width) / canvas.height, height, 1);
  sprite.renderOrder = 10;
  return sprite;
}

class Scene {
  constructor(replay, canvas) {
    this.replay = replay;
    const data = replay.data;
    const L = data.scale;
    this.L = L;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(2, window.devicePixelRatio || 1));
    timings.renderer = performance.now();
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#eef1f5');
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01 * L, 200 * L);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.4);
    sun.position.set(-0.5, -1, 2);
    this.scene.add(sun);
    // heeltoe's world: z up; a sloped run's ground is tilted so that gravity points down the screen.
    this.world = new THREE.Group();
    this.world.rotation.y = data.slope || 0;
    this.scene.add(this.world);
    this.buildGround();
    this.buildRobot();
    this.buildMarkers();
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.follow = true;
    this.resetView();
  }

  buildGround() {
    const { data } = this.replay;
    const L = this.L;
    const [lo, hi] = this.replay.xRange();
    const x0 = lo - 1.5 * L, x1 = hi + 1.5 * L;
    const depth = 0.08 * L, width = 1.6 * L;
    for (const g of data.ground) {
      const begin = Math.max(x0, g.begin ?? -Infinity), end = Math.min(x1, g.end ?? Infinity);
      if (!(end > begin)) continue;
      // The region's plane: a group through (0, 0, height) turned from +z onto its normal (an incline in 3-D).
      const plane = new THREE.Group();
      plane.position.set(0, 0, g.height);
      const n = g.normal ?? [0, 0, 1];
      plane.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), new THREE.Vector3(n[0], n[1], n[2]));
      this.world.add(plane);
      const mesh = new THREE.Mesh(new THREE.BoxGeometry(end - begin, width, depth),
        new THREE.MeshLambertMaterial({ color: frictionColor(g.friction) }));
      mesh.position.set((begin + end) / 2, 0, -depth / 2);
      plane.add(mesh);
      const label = labelSprite(`K = ${g.friction}${g.name ? ` (${g.name})` : ''}`, 0.06 * L);
      const lx = Math.min(Math.max((begin + end) / 2, lo - 0.5 * L), hi + 0.5 * L);
      label.position.set(Math.min(Math.max(lx, begin + 0.3 * L), end - 0.3 * L), 0.6 * width / 2, 0.02 * L);
      plane.add(label);
      // Stripes every metre-ish, so that sliding shows against the ground.
      const step = Math.pow(10, Math.round(Math.log10(L / 4)));
      const points = [];
      for (let x = Math.ceil(begin / step) * step; x <= end; x += step)
        points.push(new THREE.Vector3(x, -width / 2, 1e-4 * L), new THREE.Vector3(x, width / 2, 1e-4 * L));
      const lines = new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(points),
        new THREE.LineBasicMaterial({ color: 0x000000, transparent: true, opacity: 0.12 }));
      plane.add(lines);
    }
  }

  buildRobot() {
    const { data } = this.replay;
    this.links = data.bodies.map((name) => {
      const group = new THREE.Group();
      group.name = name;
      this.world.add(group);
      return group;
    });
    const body = new THREE.MeshLambertMaterial({ color: 0x8d99ae });
    const sole = new THREE.MeshLambertMaterial({ color: 0x495057 });
    this.soles = [];
    for (const s of data.shapes) {
      const parent = this.links[s.body];
      if (!parent) continue;
      const material = s.color ? new THREE.MeshLambertMaterial({ color: new THREE.Color(s.color[0], s.color[1], s.color[2]),
        opacity: s.color[3], transparent: s.color[3] < 1 }) : body;
      if (s.kind === 'capsule') {
        const a = new THREE.Vector3(...s.a), b = new THREE.Vector3(...s.b);
        const length = a.distanceTo(b);
        const mesh = new THREE.Mesh(new THREE.CapsuleGeometry(s.radius, length, 4, 12), material);
        mesh.position.copy(a).add(b).multiplyScalar(0.5);
        mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
        parent.add(mesh);
        continue;
      }
      const frame = new THREE.Object3D();
      frame.position.set(...s.position);
      frame.quaternion.set(...s.rotation);
      parent.add(frame);
      let mesh = null;
      if (s.kind === 'box') mesh = new THREE.Mesh(new THREE.BoxGeometry(...s.size), material);
      if (s.kind === 'sphere') mesh = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 20, 14), material);
      if (s.kind === 'cylinder') {
        mesh = new THREE.Mesh(new THREE.CylinderGeometry(s.radius, s.radius, s.length, 24), material);
        mesh.rotation.x = Math.PI / 2;   // three's cylinders run along y, URDF's along z
      }
      if (s.kind === 'plate') {
        // The sole's plate lies on the sole frame's xy plane, inside the foot (z of the sole frame points out of it).
        const [length, width, thickness] = s.size;
        mesh = new THREE.Mesh(new THREE.BoxGeometry(length, width, thickness), sole);
        mesh.position.set((s.heel + s.toe) / 2, 0, thickness / 2);
        this.soles.push({ name: s.name, frame, heel: s.heel, toe: s.toe });
      }
      if (mesh) frame.add(mesh);
    }
  }

  buildMarkers() {
    const { data } = this.replay;
    const L = this.L;
    this.arrows = data.contacts.map(() => {
      const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 1, 0x000000, 0.08 * L, 0.04 * L);
      // Drawn over the foot it starts under.
      for (const part of [arrow.line, arrow.cone]) { part.material.depthTest = false; part.renderOrder = 7; }
      arrow.visible = false;
      this.world.add(arrow);
      return arrow;
    });
    const dot = new THREE.SphereGeometry(0.018 * L, 16, 10);
    // Markers on top of the feet that would hide them.
    this.modeMaterials = MODE_COLORS.map((c) => new THREE.MeshBasicMaterial({ color: c, depthTest: false }));
    this.dots = data.contacts.map(() => {
      const m = new THREE.Mesh(dot, this.modeMaterials[0]);
      m.renderOrder = 5;
      m.visible = false;
      this.world.add(m);
      return m;
    });
    // The centre of mass is often inside a link: drawn over it.
    this.com = new THREE.Mesh(new THREE.SphereGeometry(0.03 * L, 20, 14),
      new THREE.MeshBasicMaterial({ color: COM_COLOR, depthTest: false }));
    this.com.renderOrder = 8;
    this.comFoot = new THREE.Mesh(new THREE.CylinderGeometry(0.035 * L, 0.035 * L, 0.004 * L, 24),
      new THREE.MeshBasicMaterial({ color: COM_COLOR }));
    this.comFoot.rotation.x = Math.PI / 2;
    const line = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(0, 0, 1)]);
    this.comLine = new THREE.Line(line, new THREE.LineDashedMaterial({ color: COM_COLOR, dashSize: 0.03 * L, gapSize: 0.02 * L }));
    this.world.add(this.com, this.comFoot, this.comLine);
    this.cops = data.feet.map(() => {
      const m = new THREE.Mesh(new THREE.CylinderGeometry(0.025 * L, 0.025 * L, 0.012 * L, 4),
        new THREE.MeshBasicMaterial({ color: COP_COLOR, depthTest: false }));
      m.rotation.x = Math.PI / 2;
      m.renderOrder = 6;
      m.visible = false;
      this.world.add(m);
      return m;
    });
  }

  resetView() {
    const com = this.replay.comAt(this.replay.locate(this.replay.start));
    this.controls.target.set(com[0], com[1], com[2]);
    this.camera.position.set(com[0] + 0.35 * this.L, com[1] - 2.2 * this.L, com[2] + 0.35 * this.L);
    this.controls.update();
  }

  // Places everything at simulated time t.
  update(t) {
    const r = this.replay;
    const where = r.locate(t);
    r.bodies.forEach((_, b) => {
      const pose = r.bodyPose(where, b);
      this.links[b].position.set(...pose.position);
      this.links[b].quaternion.set(...pose.quaternion);
    });
    // The robot's weight is drawn 0.4 of its size long (impacts' peaks would dwarf every other force), at most 1.2.
    const weight = r.data.weight > 0 ? r.data.weight : r.largestForce;
    const forceScale = weight > 0 ? (0.4 * this.L) / weight : 0;
    r.contacts.forEach((_, c) => {
      const k = r.contactAt(where, c);
      const arrow = this.arrows[c], dot = this.dots[c];
      const f = new THREE.Vector3(...k.force);
      const magnitude = f.length();
      const active = k.mode === MODE.sticking || k.mode === MODE.sliding;
      arrow.visible = active && magnitude > 0;
      if (arrow.visible) {
        arrow.position.set(...k.point);
        arrow.setDirection(f.clone().normalize());
        arrow.setLength(Math.min(1.2 * this.L, Math.max(magnitude * forceScale, 0.1 * this.L)), 0.08 * this.L, 0.04 * this.L);
        arrow.setColor(MODE_COLORS[k.mode]);
      }
      dot.visible = k.mode !== MODE.off;
      dot.position.set(...k.point);
      dot.material = this.modeMaterials[k.mode];
    });
    const com = r.comAt(where);
    this.com.position.set(...com);
    // The ground under the centre of mass: its region's plane at (x, y).
    const region = regionAt(r.data.ground, com[0]), n = region.normal ?? [0, 0, 1];
    const ground = region.height - (n[0] * com[0] + n[1] * com[1]) / n[2];
    this.comFoot.position.set(com[0], com[1], ground + 0.003 * this.L);
    const line = this.comLine.geometry.attributes.position;
    line.setXYZ(0, com[0], com[1], ground);
    line.setXYZ(1, com[0], com[1], com[2]);
    line.needsUpdate = true;
    this.comLine.computeLineDistances();
    r.feet.forEach((_, f) => {
      const p = r.copAt(where, f);
      this.cops[f].visible = p !== null;
      if (p) this.cops[f].position.set(p[0], p[1], p[2] + 0.006 * this.L);
    });
    return where;
  }

  followTo(point) {
    const target = this.controls.target;
    const d = new THREE.Vector3(point[0] - target.x, point[1] - target.y, 0);
    target.add(d);
    this.camera.position.add(d);
  }

  resize(width, height) {
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / Math.max(1, height);
    this.camera.updateProjectionMatrix();
  }

  render() {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }

  // The drawn soles' heel and toe ends, in heeltoe's world coordinates, read back from the scene graph.
  feet() {
    this.world.updateMatrixWorld(true);
    const inverse = this.world.matrixWorld.clone().invert();
    return this.soles.map((s) => {
      const at = (x) => s.frame.localToWorld(new THREE.Vector3(x, 0, 0)).applyMatrix4(inverse).toArray();
      return { name: s.name, heel: at(s.heel), toe: at(s.toe) };
    });
  }
}

// The timeline: phases as bands, events as ticks, the cursor; hover names them, click and drag scrub.
class Timeline {
  constructor(canvas, replay, seek) {
    this.canvas = canvas;
    this.replay = replay;
    this.tooltip = $('tooltip');
    let dragging = false;
    canvas.addEventListener('pointerdown', (e) => { dragging = true; canvas.setPointerCapture(e.pointerId); seek(this.axis.t(e.offsetX)); });
    canvas.addEventListener('pointermove', (e) => {
      if (dragging) seek(this.axis.t(e.offsetX));
      this.hover(e);
    });
    canvas.addEventListener('pointerup', () => { dragging = false; });
    canvas.addEventListener('pointerleave', () => { this.tooltip.hidden = true; });
  }
  hover(e) {
    const event = eventAt(this.axis, this.replay.events, e.offsetX);
    let text = '';
    if (event) text = `${formatTime(event.t)}: ${event.condition}\n${event.from} → ${event.to}`;
    else {
      const p = phaseAt(this.replay.phases, this.axis.t(e.offsetX));
      if (p) text = `${p.name}\n${formatTime(p.begin)} – ${formatTime(p.end)}`;
    }
    this.tooltip.hidden = !text;
    this.tooltip.textContent = text;
    this.tooltip.style.left = `${e.clientX + 12}px`;
    this.tooltip.style.top = `${e.clientY - 48}px`;
  }
  draw(t) {
    const c = this.canvas, ratio = window.devicePixelRatio || 1;
    const width = c.clientWidth, height = c.clientHeight;
    c.width = width * ratio;
    c.height = height * ratio;
    const g = c.getContext('2d');
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    const r = this.replay;
    this.axis = new TimeAxis(r.start, r.end, 8, width - 8);
    const a = this.axis;
    g.fillStyle = '#f8f9fa';
    g.fillRect(0, 0, width, height);
    const bandTop = 4, bandHeight = height - 26;
    for (const p of r.phases) {
      g.fillStyle = phaseColor(p.name);
      g.fillRect(a.x(p.begin), bandTop, Math.max(1, a.x(p.end) - a.x(p.begin)), bandHeight);
    }
    g.strokeStyle = '#343a40';
    g.lineWidth = 1;
    for (const e of r.events) {
      const x = Math.round(a.x(e.t)) + 0.5;
      g.beginPath();
      g.moveTo(x, bandTop + bandHeight * 0.45);
      g.lineTo(x, bandTop + bandHeight);
      g.stroke();
    }
    g.fillStyle = '#495057';
    g.font = '11px system-ui, sans-serif';
    g.textBaseline = 'top';
    for (const v of ticks(r.start, r.end, Math.max(2, Math.floor(width / 90)))) {
      const x = a.x(v);
      g.fillRect(x, bandTop + bandHeight, 1, 4);
      g.fillText(`${+v.toFixed(6)} s`, x + 2, bandTop + bandHeight + 6);
    }
    const x = a.x(t);
    g.fillStyle = '#e03131';
    g.fillRect(x - 1, 0, 2, bandTop + bandHeight + 4);
  }
}

// The plot pane: the chosen columns over the run, a cursor at the scene's time; a click seeks.
class Plot {
  constructor(canvas, select, replay, seek) {
    this.canvas = canvas;
    this.select = select;
    this.replay = replay;
    const names = replay.data.plot_columns;
    const chosen = new Set(defaultColumns(names));
    for (const n of names) {
      const o = document.createElement('option');
      o.value = n;
      o.textContent = n;
      o.selected = chosen.has(n);
      select.appendChild(o);
    }
    canvas.addEventListener('pointerdown', (e) => this.axis && seek(this.axis.t(e.offsetX)));
  }
  chosen() { return Array.from(this.select.selectedOptions).map((o) => o.value); }
  draw(t) {
    const c = this.canvas, ratio = window.devicePixelRatio || 1;
    const width = c.clientWidth, height = c.clientHeight;
    c.width = width * ratio;
    c.height = height * ratio;
    const g = c.getContext('2d');
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    g.fillStyle = '#ffffff';
    g.fillRect(0, 0, width, height);
    const r = this.replay;
    const names = this.chosen();
    const columns = names.map((n) => r.column(n)).filter(Boolean);
    const [lo, hi] = valueRange(columns);
    const left = 52, right = width - 8, top = 8, bottom = height - 22;
    this.axis = new TimeAxis(r.start, r.end, left, right);
    const y = (v) => bottom - ((v - lo) / (hi - lo)) * (bottom - top);
    g.strokeStyle = '#dee2e6';
    g.fillStyle = '#495057';
    g.font = '11px system-ui, sans-serif';
    for (const v of ticks(lo, hi, 5)) {
      g.beginPath();
      g.moveTo(left, y(v));
      g.lineTo(right, y(v));
      g.stroke();
      g.fillText(`${+v.toPrecision(4)}`, 4, y(v) + 4);
    }
    for (const v of ticks(r.start, r.end, Math.max(2, Math.floor(width / 90)))) g.fillText(`${+v.toFixed(6)}`, this.axis.x(v) - 8, height - 6);
    columns.forEach((col, k) => {
      g.strokeStyle = `hsl(${(k * 137.5) % 360}, 65%, 42%)`;
      g.lineWidth = 1.3;
      g.beginPath();
      const step = Math.max(1, Math.floor(col.length / (2 * (right - left))));
      for (let i = 0; i < col.length; i += step) {
        const px = this.axis.x(r.time[i]), py = y(col[i]);
        if (i === 0) g.moveTo(px, py); else g.lineTo(px, py);
      }
      g.stroke();
      g.fillStyle = g.strokeStyle;
      g.fillText(names[k], left + 6 + 0, top + 12 * (k + 1));
    });
    g.fillStyle = '#e03131';
    g.fillRect(this.axis.x(t) - 1, top, 2, bottom - top);
  }
}

function legend() {
  const items = [[MODE_COLORS[MODE.sticking], 'sticking'], [MODE_COLORS[MODE.sliding], 'sliding'],
    [MODE_COLORS[MODE.released], 'released (touching, no force)'], [COM_COLOR, 'centre of mass and its ground projection'],
    [COP_COLOR, 'centre of pressure under a sole']];
  $('legend').innerHTML = items.map(([c, t]) => `<div><span style="background:${c}"></span>${t}</div>`).join('');
}

// Milliseconds since navigation at each step of the start (the load time that docs/viewer.md reports).
const timings = { script: performance.now() };

function start() {
  const data = JSON.parse($('heeltoe-replay').textContent);
  timings.parsed = performance.now();
  const replay = new Replay(data);
  timings.decoded = performance.now();
  document.title = `heeltoe view: ${data.title}`;
  $('title').textContent = data.title;
  $('subtitle').textContent = `${data.description} — ${data.state}`;
  const scene = new Scene(replay, $('view'));
  timings.scene = performance.now();
  const clock = new Clock(replay.start, replay.end);
  let dirty = true;
  const seek = (t) => { clock.seek(t); dirty = true; return clock.t; };
  const timeline = new Timeline($('timeline'), replay, seek);
  const plot = new Plot($('plot'), $('columns'), replay, seek);
  $('columns').addEventListener('change', () => { dirty = true; });
  legend();

  const play = $('play');
  const showPlaying = () => { play.textContent = clock.playing ? '❚❚' : '▶'; play.title = clock.playing ? 'pause (space)' : 'play (space)'; };
  const toggle = () => { if (clock.playing) clock.pause(); else clock.play(); showPlaying(); dirty = true; };
  play.addEventListener('click', toggle);
  const stepEvent = (next) => {
    const t = next ? nextEventTime(replay.events, clock.t) : previousEventTime(replay.events, clock.t);
    if (t !== null) { clock.pause(); showPlaying(); seek(t); }
    return clock.t;
  };
  $('next').addEventListener('click', () => stepEvent(true));
  $('previous').addEventListener('click', () => stepEvent(false));
  const speed = $('speed'), speedText = $('speed-text');
  const setSpeed = (s) => {
    clock.setSpeed(s);
    speed.value = String(sliderFromSpeed(clock.speed));
    speedText.textContent = `${clock.speed.toPrecision(2)}×`;
    return clock.speed;
  };
  speed.addEventListener('input', () => setSpeed(speedFromSlider(Number(speed.value))));
  setSpeed(1);
  const follow = $('follow');
  follow.addEventListener('change', () => { scene.follow = follow.checked; });
  $('reset').addEventListener('click', () => { scene.resetView(); dirty = true; });
  window.addEventListener('keydown', (e) => {
    if (e.target && e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { e.preventDefault(); toggle(); }
    if (e.key === ']') stepEvent(true);
    if (e.key === '[') stepEvent(false);
    if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
      const i = replay.locate(clock.t).i + (e.key === 'ArrowRight' ? 1 : -1);
      seek(replay.time[Math.min(replay.frames - 1, Math.max(0, i))]);
    }
  });

  const sceneBox = $('scene');
  const resize = () => { scene.resize(sceneBox.clientWidth, sceneBox.clientHeight); dirty = true; };
  new ResizeObserver(resize).observe(sceneBox);
  resize();

  let frames = 0, firstFrame = null, last = performance.now(), where = null;
  const readout = $('readout');
  const loop = (now) => {
    const wall = (now - last) / 1000;
    last = now;
    if (clock.playing) { clock.advance(wall); dirty = true; if (!clock.playing) showPlaying(); }
    where = scene.update(clock.t);
    if (scene.follow) scene.followTo(replay.comAt(where));
    scene.render();
    if (dirty) {
      timeline.draw(clock.t);
      plot.draw(clock.t);
      const modes = replay.contacts.map((c, k) => `${c.name}: ${MODE_NAMES[replay.contactAt(where, k).mode]}`)
        .filter((s) => !s.endsWith(': off'));
      readout.textContent = `t = ${formatTime(clock.t)}   ${replay.phaseAt(where)}\n${modes.join('\n')}`;
      dirty = false;
    }
    frames += 1;
    if (firstFrame === null) timings.firstFrame = firstFrame = performance.now();
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);

  window.heeltoe = {
    ready: true,
    start: replay.start,
    end: replay.end,
    frames: replay.frames,
    events: () => replay.events.map((e) => ({ ...e })),
    time: () => clock.t,
    seek: (t) => { const s = seek(t); scene.update(s); return s; },
    play: () => { clock.play(); showPlaying(); },
    pause: () => { clock.pause(); showPlaying(); },
    playing: () => clock.playing,
    setSpeed,
    speed: () => clock.speed,
    nextEvent: () => stepEvent(true),
    previousEvent: () => stepEvent(false),
    renderedFrames: () => frames,
    firstFrameMs: () => firstFrame,
    timings: () => ({ ...timings }),
    feet: () => { scene.update(clock.t); return scene.feet(); },
    com: () => replay.comAt(replay.locate(clock.t)),
    setFollow: (on) => { follow.checked = !!on; scene.follow = !!on; },
  };
}

try {
  start();
} catch (error) {
  console.error(error);
  showError(error && error.message ? error.message : String(error));
}
