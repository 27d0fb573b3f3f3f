// Shared by the bench page (page.js) and its driver (run.mjs): median and min–max of a
// list of times in ms, rounded to 0.1 µs, with the samples kept.

/** @param {number[]} xs */
export function stats(xs) {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  const median = s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
  const r = (x) => Math.round(x * 1e4) / 1e4;
  return { median_ms: r(median), min_ms: r(s[0]), max_ms: r(s[s.length - 1]), runs: s.length, samples_ms: s.map(r) };
}
