// Colours of the page: contact modes, phases, friction.

export const MODE = { off: 0, sticking: 1, sliding: 2, released: 3 };
export const MODE_NAMES = ['off', 'sticking', 'sliding', 'released'];
export const MODE_COLORS = ['#9aa0a6', '#2e9e44', '#f08c00', '#8a8f98'];
export const COM_COLOR = '#d6336c';
export const COP_COLOR = '#7048e8';

// The paper's phases (seed 001 Fig. 6) have fixed colours; any other phase name a muted colour of its own.
const PAPER_PHASES = {
  'I': '#74c0fc', "I'": '#a5d8ff', 'II': '#ffc078', "II'": '#ffd8a8', 'III': '#8ce99a', "III'": '#b2f2bb',
  'IV': '#ffa8a8', 'start': '#dee2e6', 'end': '#dee2e6', 'turnover': '#495057',
};

export function hashText(text) {
  let h = 2166136261;
  for (let i = 0; i < text.length; i++) h = Math.imul(h ^ text.charCodeAt(i), 16777619);
  return h >>> 0;
}

export function phaseColor(name) {
  if (PAPER_PHASES[name]) return PAPER_PHASES[name];
  const hue = hashText(name) % 360;
  return `hsl(${hue}, 35%, 78%)`;
}

// Friction ratio K → colour: ice blue near 0, grey-green at 0.5, brown from 1 up.
export function frictionColor(K) {
  const k = Math.max(0, Math.min(1, K));
  const ice = [190, 225, 245], mid = [170, 180, 160], high = [150, 120, 90];
  const [a, b, s] = k < 0.5 ? [ice, mid, k / 0.5] : [mid, high, (k - 0.5) / 0.5];
  const c = a.map((x, i) => Math.round(x + s * (b[i] - x)));
  return (c[0] << 16) | (c[1] << 8) | c[2];
}

export function formatTime(t) {
  return `${t.toFixed(3)} s`;
}
