// Numbers as the page shows them: six significant digits, no trailing zeros; null as "–".
export function formatValue(value) {
  if (value === null || value === undefined) return '–';
  if (typeof value === 'number') {
    if (!Number.isFinite(value)) return String(value);
    if (Number.isInteger(value) && Math.abs(value) < 1e9) return String(value);
    return String(Number(value.toPrecision(6)));
  }
  return String(value);
}

// Design colours: the first design (the initial one) pale grey, the others distinct hues.
const PALETTE = ['#8d96a0', '#1f6fd1', '#d35400', '#16a085', '#8e44ad', '#c0392b', '#2c3e50'];
export function designColour(index) {
  return PALETTE[Math.min(index, PALETTE.length - 1)];
}
