// The player's clock: simulated time, advanced by wall time times the speed while playing, held in [start, end].

export const SPEED_MIN = 0.1, SPEED_MAX = 4;

export class Clock {
  constructor(start, end) {
    this.start = start;
    this.end = end;
    this.t = start;
    this.playing = false;
    this.speed = 1;
  }
  seek(t) {
    this.t = Math.min(this.end, Math.max(this.start, t));
    return this.t;
  }
  setSpeed(s) {
    if (!Number.isFinite(s)) return this.speed;
    this.speed = Math.min(SPEED_MAX, Math.max(SPEED_MIN, s));
    return this.speed;
  }
  play() {
    if (this.t >= this.end) this.t = this.start;   // play at the end starts over
    this.playing = true;
  }
  pause() { this.playing = false; }
  // Advances by `wallSeconds` of wall time; stops at the end.
  advance(wallSeconds) {
    if (!this.playing) return this.t;
    this.t += Math.max(0, wallSeconds) * this.speed;
    if (this.t >= this.end) {
      this.t = this.end;
      this.playing = false;
    }
    return this.t;
  }
}

// The speed slider is logarithmic: position in [0, 1] ↔ speed in [0.1, 4].
export function speedFromSlider(u) {
  return SPEED_MIN * Math.pow(SPEED_MAX / SPEED_MIN, Math.min(1, Math.max(0, u)));
}
export function sliderFromSpeed(s) {
  return Math.log(s / SPEED_MIN) / Math.log(SPEED_MAX / SPEED_MIN);
}
