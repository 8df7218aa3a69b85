// Small helpers shared by the viewer's modules: number checks, searching increasing time arrays, axis steps,
// and pose arrays applied to three.js objects.

export const isNum = (v) => typeof v === 'number' && Number.isFinite(v);
export const clamp = (v, a, b) => Math.min(b, Math.max(a, v));

/** The last index i with arr[i] <= v (arr increasing); 0 if v < arr[0]. */
export function lastLE(arr, v) {
  let lo = 0;
  let hi = arr.length - 1;
  if (v < arr[0]) return 0;
  if (v >= arr[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (arr[mid] <= v) lo = mid;
    else hi = mid;
  }
  return lo;
}

export function nearestIndex(arr, v) {
  const i = lastLE(arr, v);
  if (i + 1 < arr.length && Math.abs(arr[i + 1] - v) < Math.abs(v - arr[i])) return i + 1;
  return i;
}

/** A round step (1, 2 or 5 x 10^n) cutting range into about n parts: plot ticks, grid spacing. */
export function niceStep(range, n) {
  const raw = range / n;
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  return (m < 1.5 ? 1 : m < 3 ? 2 : m < 7 ? 5 : 10) * p;
}

/** Poses obj with the data pose p[o .. o+6] = x, y, z, qw, qx, qy, qz. */
export function setPose(obj, p, o = 0) {
  obj.position.set(p[o], p[o + 1], p[o + 2]);
  obj.quaternion.set(p[o + 4], p[o + 5], p[o + 6], p[o + 3]); // three takes x, y, z, w
}
