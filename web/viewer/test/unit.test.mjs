// The page's own logic without a browser (node --test): decoding, finding rows, blending, events, the clock, the
// axes. ctest runs it as viewer_unit.
import assert from 'node:assert/strict';
import { test } from 'node:test';

import { TimeAxis, defaultColumns, eventAt, phaseAt, ticks, valueRange } from '../src/axis.js';
import { Clock, SPEED_MAX, SPEED_MIN, sliderFromSpeed, speedFromSlider } from '../src/clock.js';
import {
  Replay, blend, blendQuaternion, decodeBase64, lastAtOrBefore, locate, nextEventTime, previousEventTime, regionAt,
  typedArray,
} from '../src/replay.js';
import { frictionColor, phaseColor } from '../src/style.js';

const b64 = (typed) => Buffer.from(typed.buffer, typed.byteOffset, typed.byteLength).toString('base64');

test('base64 arrays decode to the numbers written (little-endian float64, float32, uint16, uint8)', () => {
  const values = new Float64Array([0, -1.5, 1e-300, 4.123456789012345, Math.PI]);
  assert.deepEqual(Array.from(typedArray(b64(values), Float64Array)), Array.from(values));
  const f = new Float32Array([0.5, -2, 3.25]);
  assert.deepEqual(Array.from(typedArray(b64(f), Float32Array)), [0.5, -2, 3.25]);
  assert.deepEqual(Array.from(typedArray(b64(new Uint16Array([1, 65535])), Uint16Array)), [1, 65535]);
  assert.deepEqual(Array.from(decodeBase64('AAEC')), [0, 1, 2]);
  assert.throws(() => typedArray('AAEC', Float64Array), /broken length/);
  assert.equal(typedArray('', Float64Array).length, 0);
});

test('the row at a time: the last at or before it, the later of two rows of one instant, no blend across them', () => {
  const time = new Float64Array([0, 0.01, 0.02, 0.02, 0.03]);
  assert.equal(lastAtOrBefore(time, -1), 0);
  assert.equal(lastAtOrBefore(time, 0.015), 1);
  assert.equal(lastAtOrBefore(time, 0.02), 3);
  assert.equal(lastAtOrBefore(time, 9), 4);
  assert.deepEqual(locate(time, 0.01), { i: 1, j: 1, w: 0 });
  const mid = locate(time, 0.015);
  assert.equal(mid.i, 1);
  assert.equal(mid.j, 2);
  assert.ok(Math.abs(mid.w - 0.5) < 1e-12);
  assert.deepEqual(locate(time, 0.02), { i: 3, j: 3, w: 0 });
  assert.deepEqual(locate(time, 5), { i: 4, j: 4, w: 0 });
});

test('blending: exact at a row, linear between, a NaN (no centre of pressure) keeps the earlier row', () => {
  const v = new Float64Array([1, 2, 3, 11, 12, 13]);   // 2 rows × 1 item × 3
  assert.equal(blend(v, { i: 0, j: 0, w: 0 }, 1, 0, 3, 1), 2);
  assert.equal(blend(v, { i: 0, j: 1, w: 0.25 }, 1, 0, 3, 0), 3.5);
  const n = new Float64Array([1, NaN]);
  assert.equal(blend(n, { i: 0, j: 1, w: 0.5 }, 1, 0, 1, 0), 1);
  const q = new Float32Array([0, 0, 0, 1, 0, 0, Math.SQRT1_2, Math.SQRT1_2]);
  const half = blendQuaternion(q, { i: 0, j: 1, w: 0.5 }, 1, 0);
  assert.ok(Math.abs(Math.hypot(...half) - 1) < 1e-12);
  assert.ok(Math.abs(2 * Math.atan2(half[2], half[3]) - Math.PI / 4) < 1e-6);
  // A quaternion and its negative are one rotation: the blend goes the short way.
  const flip = new Float32Array([0, 0, 0, 1, 0, 0, 0, -1]);
  assert.deepEqual(blendQuaternion(flip, { i: 0, j: 1, w: 0.5 }, 1, 0), [0, 0, 0, 1]);
});

test('events: the next is after t, the previous before it; an event at t is neither', () => {
  const events = [{ t: 0 }, { t: 1 }, { t: 1 }, { t: 2.5 }];
  assert.equal(nextEventTime(events, 0), 1);
  assert.equal(nextEventTime(events, 1), 2.5);
  assert.equal(nextEventTime(events, 2.5), null);
  assert.equal(previousEventTime(events, 2.5), 1);
  assert.equal(previousEventTime(events, 0), null);
});

test('the clock: speed held in [0.1, 4], play stops at the end, play at the end starts over', () => {
  const c = new Clock(0, 2);
  assert.equal(c.setSpeed(10), SPEED_MAX);
  assert.equal(c.setSpeed(0.01), SPEED_MIN);
  assert.equal(c.setSpeed(NaN), SPEED_MIN);
  c.setSpeed(2);
  c.advance(0.5);
  assert.equal(c.t, 0, 'paused: no advance');
  c.play();
  c.advance(0.25);
  assert.equal(c.t, 0.5);
  c.advance(10);
  assert.equal(c.t, 2);
  assert.equal(c.playing, false);
  c.play();
  assert.equal(c.t, 0);
  assert.equal(c.seek(-3), 0);
  assert.equal(c.seek(7), 2);
  for (const s of [0.1, 0.5, 1, 4]) assert.ok(Math.abs(speedFromSlider(sliderFromSpeed(s)) - s) < 1e-12);
});

test('axes: time and pixel both ways, round ticks, the event under the pointer, the phase at a time', () => {
  const a = new TimeAxis(0, 10, 100, 300);
  assert.equal(a.x(5), 200);
  assert.equal(a.t(200), 5);
  assert.equal(a.t(0), 0, 'clamped to the run');
  assert.deepEqual(ticks(0, 1, 5).map((x) => +x.toFixed(12)), [0, 0.2, 0.4, 0.6, 0.8, 1]);
  assert.deepEqual(ticks(0, 20, 4), [0, 5, 10, 15, 20]);
  const events = [{ t: 1 }, { t: 5 }];
  assert.equal(eventAt(a, events, 201).t, 5);
  assert.equal(eventAt(a, events, 150), null);
  const phases = [{ begin: 0, end: 2, name: 'I' }, { begin: 2, end: 10, name: 'II' }];
  assert.equal(phaseAt(phases, 2).name, 'II');
  assert.equal(phaseAt(phases, 10).name, 'II');
  assert.equal(phaseAt(phases, 11), null);
  assert.deepEqual(valueRange([[1, 1]]), [0.45, 1.55]);
  assert.deepEqual(defaultColumns(['q.base_x', 'q.right_knee', 'q.root_joint.qw', 'f.x.n']), ['q.right_knee']);
});

test('colours: fixed for the paper phases, stable for others; friction from ice to rough', () => {
  assert.equal(phaseColor('I'), phaseColor('I'));
  assert.notEqual(phaseColor('I'), phaseColor('II'));
  assert.equal(phaseColor('rear flat sticking + front air'), phaseColor('rear flat sticking + front air'));
  assert.notEqual(frictionColor(0.02), frictionColor(0.5));
  assert.equal(frictionColor(5), frictionColor(1));
});

test('a replay is refused when its arrays do not fit its sizes, and read when they do', () => {
  const t = new Float64Array([0, 1]);
  const data = {
    format: 'heeltoe-replay-1', frames: 2, time: b64(t), bodies: ['a'], contacts: [], feet: [],
    body_position: b64(new Float64Array([0, 0, 0, 1, 0, 0])), body_rotation: b64(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1])),
    com: b64(new Float64Array(6)), contact_point: '', contact_force: '', contact_mode: '', cop: '',
    phase_index: b64(new Uint16Array([0, 0])), phase_names: ['I'], plot_values: b64(new Float32Array([3, 4])),
    plot_columns: ['q.a'], events: [], phases: [], ground: [{ begin: null, end: 2, friction: 0.5, height: 0 }, { begin: 2, end: null, friction: 0.1, height: 0 }],
  };
  const r = new Replay(data);
  assert.deepEqual(r.bodyPose(r.locate(0.5), 0).position, [0.5, 0, 0]);
  assert.deepEqual(Array.from(r.column('q.a')), [3, 4]);
  assert.equal(r.phaseAt(r.locate(1)), 'I');
  assert.equal(regionAt(data.ground, 2).friction, 0.1);
  assert.equal(regionAt(data.ground, -1e9).friction, 0.5);
  assert.throws(() => new Replay({ ...data, com: b64(new Float64Array(3)) }), /inconsistent/);
  assert.throws(() => new Replay({ format: 'other' }), /no heeltoe replay/);
});
