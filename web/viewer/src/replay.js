// The replay's data as `heeltoe view` writes it (apps/view_page.cpp): typed arrays decoded from base64, and what the
// player asks of them: the row at a time, values between two rows, the events around a time. No kinematics here:
// every placement was computed by heeltoe; between two rows the page only blends them.

export function decodeBase64(text) {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

// A little-endian array of `Type` (Float64Array, Float32Array, Uint16Array, Uint8Array) from base64.
export function typedArray(text, Type) {
  const bytes = decodeBase64(text || '');
  if (bytes.length % Type.BYTES_PER_ELEMENT !== 0) throw new Error('a data array of the page has a broken length');
  return new Type(bytes.buffer, 0, bytes.length / Type.BYTES_PER_ELEMENT);
}

// Index of the last entry of the sorted `values` that is <= x (0 if none is).
export function lastAtOrBefore(values, x) {
  let lo = 0, hi = values.length - 1;
  if (hi < 0 || x < values[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (values[mid] <= x) lo = mid; else hi = mid - 1;
  }
  return lo;
}

// Where time t falls: row i, the next row j and the weight w of j (0: exactly row i). At an event the CSV has two
// rows with the same t (before and after): the later one is shown, and no blend crosses them.
export function locate(time, t) {
  const n = time.length;
  const i = lastAtOrBefore(time, t);
  if (i + 1 >= n || t <= time[i]) return { i, j: i, w: 0 };
  const j = i + 1;
  const span = time[j] - time[i];
  const w = span > 0 ? Math.min(1, Math.max(0, (t - time[i]) / span)) : 0;
  return { i, j, w };
}

// Component k of an item's vector at a location: values laid out as (row × items × width).
export function blend(values, where, items, item, width, k) {
  const a = values[(where.i * items + item) * width + k];
  if (where.w === 0) return a;
  const b = values[(where.j * items + item) * width + k];
  if (!Number.isFinite(a) || !Number.isFinite(b)) return a;
  return a + where.w * (b - a);
}

// A unit quaternion (x y z w) blended between two rows (normalised linear blend, shorter way round).
export function blendQuaternion(values, where, items, item) {
  const o = (where.i * items + item) * 4;
  const q = [values[o], values[o + 1], values[o + 2], values[o + 3]];
  if (where.w !== 0) {
    const p = (where.j * items + item) * 4;
    let dot = 0;
    for (let k = 0; k < 4; k++) dot += q[k] * values[p + k];
    const s = dot < 0 ? -1 : 1;
    for (let k = 0; k < 4; k++) q[k] += where.w * (s * values[p + k] - q[k]);
  }
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  return n > 0 ? q.map((x) => x / n) : [0, 0, 0, 1];
}

// The first event after t and the last before t (times equal to t within 1e-9 s are neither).
export function nextEventTime(events, t) {
  for (const e of events) if (e.t > t + 1e-9) return e.t;
  return null;
}
export function previousEventTime(events, t) {
  let found = null;
  for (const e of events) if (e.t < t - 1e-9) found = e.t;
  return found;
}

export class Replay {
  constructor(data) {
    if (!data || data.format !== 'heeltoe-replay-1') throw new Error('this page holds no heeltoe replay data');
    this.data = data;
    this.frames = data.frames;
    this.time = typedArray(data.time, Float64Array);
    if (this.time.length !== this.frames || this.frames < 1) throw new Error('the replay has no rows');
    this.bodies = data.bodies;
    this.contacts = data.contacts;
    this.feet = data.feet;
    this.bodyPosition = typedArray(data.body_position, Float64Array);
    this.bodyRotation = typedArray(data.body_rotation, Float32Array);
    this.com = typedArray(data.com, Float64Array);
    this.contactPoint = typedArray(data.contact_point, Float64Array);
    this.contactForce = typedArray(data.contact_force, Float32Array);
    this.contactMode = typedArray(data.contact_mode, Uint8Array);
    this.cop = typedArray(data.cop, Float64Array);
    this.phaseIndex = typedArray(data.phase_index, Uint16Array);
    this.plotValues = typedArray(data.plot_values, Float32Array);
    const nb = this.bodies.length, nc = this.contacts.length, nf = this.feet.length, n = this.frames;
    const sizes = [[this.bodyPosition, n * nb * 3], [this.bodyRotation, n * nb * 4], [this.com, n * 3],
      [this.contactPoint, n * nc * 3], [this.contactForce, n * nc * 3], [this.contactMode, n * nc],
      [this.cop, n * nf * 3], [this.plotValues, n * data.plot_columns.length]];
    for (const [array, size] of sizes) if (array.length !== size) throw new Error('the replay data is inconsistent');
    this.start = this.time[0];
    this.end = this.time[n - 1];
    this.events = data.events;
    this.phases = data.phases;
    // The largest force of the run scales the arrows.
    let largest = 0;
    for (let i = 0; i < this.contactForce.length; i += 3)
      largest = Math.max(largest, Math.hypot(this.contactForce[i], this.contactForce[i + 1], this.contactForce[i + 2]));
    this.largestForce = largest;
  }

  locate(t) { return locate(this.time, t); }
  bodyPose(where, b) {
    const nb = this.bodies.length;
    return {
      position: [0, 1, 2].map((k) => blend(this.bodyPosition, where, nb, b, 3, k)),
      quaternion: blendQuaternion(this.bodyRotation, where, nb, b),
    };
  }
  comAt(where) { return [0, 1, 2].map((k) => blend(this.com, where, 1, 0, 3, k)); }
  contactAt(where, c) {
    const nc = this.contacts.length;
    return {
      point: [0, 1, 2].map((k) => blend(this.contactPoint, where, nc, c, 3, k)),
      force: [0, 1, 2].map((k) => blend(this.contactForce, where, nc, c, 3, k)),
      mode: this.contactMode[where.i * nc + c],
    };
  }
  copAt(where, f) {
    const nf = this.feet.length;
    const p = [0, 1, 2].map((k) => blend(this.cop, where, nf, f, 3, k));
    return Number.isFinite(p[0]) ? p : null;
  }
  phaseAt(where) { return this.data.phase_names[this.phaseIndex[where.i]] ?? ''; }
  column(name) {
    const c = this.data.plot_columns.indexOf(name);
    return c < 0 ? null : this.plotValues.subarray(c * this.frames, (c + 1) * this.frames);
  }
  // The x range the robot covers over the run (for the ground's extent).
  xRange() {
    let lo = Infinity, hi = -Infinity;
    for (let i = 0; i < this.bodyPosition.length; i += 3) {
      lo = Math.min(lo, this.bodyPosition[i]);
      hi = Math.max(hi, this.bodyPosition[i]);
    }
    return [lo, hi];
  }
}

// Friction region at x: the one whose [begin, end) holds it.
export function regionAt(ground, x) {
  for (const g of ground) {
    const begin = g.begin ?? -Infinity, end = g.end ?? Infinity;
    if (x >= begin && x < end) return g;
  }
  return ground[ground.length - 1];
}
