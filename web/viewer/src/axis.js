// Time ↔ pixel mapping of the timeline and the plot, their ticks, and what the pointer is over.

export class TimeAxis {
  constructor(start, end, left, right) {
    this.start = start;
    this.end = end > start ? end : start + 1;
    this.left = left;
    this.right = right;
  }
  x(t) { return this.left + ((t - this.start) / (this.end - this.start)) * (this.right - this.left); }
  t(x) {
    const u = (x - this.left) / (this.right - this.left);
    return this.start + Math.min(1, Math.max(0, u)) * (this.end - this.start);
  }
}

// Round tick values over [lo, hi], about `count` of them.
export function ticks(lo, hi, count = 8) {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / count;
  const power = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw) ?? 10 * power;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push(Math.abs(v) < 1e-12 * step ? 0 : v);
  return out;
}

// The event whose tick is nearest pixel x, within `slack` pixels, or null.
export function eventAt(axis, events, x, slack = 4) {
  let best = null, distance = slack;
  for (const e of events) {
    const d = Math.abs(axis.x(e.t) - x);
    if (d <= distance) { best = e; distance = d; }
  }
  return best;
}

// The phase band over time t, or null.
export function phaseAt(phases, t) {
  for (const p of phases) if (t >= p.begin && t < p.end) return p;
  const last = phases[phases.length - 1];
  return last && t === last.end ? last : null;
}

// The range of the chosen plot columns, padded by 5 %.
export function valueRange(columns) {
  let lo = Infinity, hi = -Infinity;
  for (const c of columns) for (const v of c) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  if (!Number.isFinite(lo)) return [0, 1];
  if (hi - lo < 1e-12) { lo -= 0.5; hi += 0.5; }
  const pad = 0.05 * (hi - lo);
  return [lo - pad, hi + pad];
}

// The default plot: the joint angles (q columns of the joints, not the base).
export function defaultColumns(names) {
  const joints = names.filter((n) => n.startsWith('q.') && !n.startsWith('q.base_') && !n.startsWith('q.root_joint.'));
  return joints.length ? joints : names.slice(0, 1);
}
