// scaling.svg for `npm run bench`: time against cells, log–log, one panel per stage, one
// line per contender (median; whiskers min–max). Hand-written SVG, no plotting library.

const COLORS = {
  native: { stroke: '#1b7837', dash: '', marker: 'circle', name: 'kiretsu native' },
  wasm: { stroke: '#e66101', dash: '8 4', marker: 'square', name: 'kiretsu wasm (Chromium)' },
  peer: { stroke: '#5e3c99', dash: '11 3 2 3', marker: 'triangle', name: 'JS peer (Chromium)' },
  peer_sampling: { stroke: '#a6761d', dash: '2 3', marker: 'diamond', name: 'JS peer: sampling' },
  peer_voronoi: { stroke: '#2166ac', dash: '5 3', marker: 'circle', name: 'JS peer: Voronoi + graph' },
};

const PANELS = [
  { stage: 'pattern', title: 'pattern (sampling + Voronoi + graph)', series: ['native', 'wasm', 'peer'], ref: 'nlogn' },
  { stage: 'propagate_all', title: 'strike + full propagation', series: ['native', 'wasm', 'peer'] },
  { stage: 'end_to_end', title: 'end to end', series: ['native', 'wasm', 'peer'] },
  { stage: 'one_step', title: 'strike + one step', series: ['native', 'wasm', 'peer'], goal: 1 },
  { stage: 'render', title: 'render one 1280×720 frame (kiretsu)', series: ['native', 'wasm'] },
  {
    stage: 'parts', title: 'the JS peer\'s pattern, by part', legend: true,
    series: [['peer_sampling', 'peer', 'sampling'], ['peer_voronoi', 'peer', 'voronoi_graph'], ['peer', 'peer', 'pattern'], ['wasm', 'wasm', 'pattern']],
  },
];

const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
const n1 = (x) => Math.round(x * 10) / 10;

/** A time in ms as words: 50 µs, 2 ms, 300 ms, 2 s. */
function timeLabel(ms) {
  const t = (x) => (Number.isInteger(x) ? `${x}` : `${Math.round(x * 100) / 100}`);
  if (ms < 1) return `${t(Math.round(ms * 1000 * 100) / 100)} µs`;
  if (ms >= 1000) return `${t(ms / 1000)} s`;
  return `${t(ms)} ms`;
}

/** A cell count, two significant digits: 980, 3.9k, 15k, 240k. */
function cellsLabel(n) {
  if (n < 1000) return `${n}`;
  const k = n / 1000;
  return k < 10 ? `${k.toFixed(1)}k` : `${Math.round(k)}k`;
}

function marker(kind, x, y, color) {
  const s = 4;
  switch (kind) {
    case 'square': return `<rect x="${n1(x - s)}" y="${n1(y - s)}" width="${2 * s}" height="${2 * s}" fill="${color}"/>`;
    case 'triangle': return `<path d="M${n1(x)},${n1(y - s - 1)} L${n1(x + s + 1)},${n1(y + s)} L${n1(x - s - 1)},${n1(y + s)} Z" fill="${color}"/>`;
    case 'diamond': return `<path d="M${n1(x)},${n1(y - s - 1)} L${n1(x + s + 1)},${n1(y)} L${n1(x)},${n1(y + s + 1)} L${n1(x - s - 1)},${n1(y)} Z" fill="${color}"/>`;
    default: return `<circle cx="${n1(x)}" cy="${n1(y)}" r="${s}" fill="${color}"/>`;
  }
}

function legendEntry(key, x, y) {
  const c = COLORS[key];
  return `<line x1="${x}" y1="${y}" x2="${x + 34}" y2="${y}" stroke="${c.stroke}" stroke-width="2.2" stroke-dasharray="${c.dash}"/>` +
    marker(c.marker, x + 17, y, c.stroke) +
    `<text x="${x + 42}" y="${y + 4}">${esc(c.name)}</text>`;
}

/** The SVG document for the merged results (report.mjs's doc). */
export function scalingSvg(doc) {
  const rows = doc.rows;
  const cols = 3, pw = 430, ph = 330, top = 96, left = 10;
  const W = left * 2 + cols * pw, H = top + Math.ceil(PANELS.length / cols) * ph + 34;
  const out = [];
  out.push(`<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif" font-size="12" fill="#222">`);
  out.push(`<rect width="${W}" height="${H}" fill="#fff"/>`);
  out.push(`<text x="${W / 2}" y="26" font-size="18" font-weight="bold" text-anchor="middle">kiretsu: time against cells (log–log): median, whiskers min–max</text>`);
  const m = doc.machine;
  out.push(`<text x="${W / 2}" y="46" font-size="12" text-anchor="middle" fill="#555">${esc(`${m.cpu}, ${m.cores} cores (shared, load ${m.load_average_start ?? '?'} → ${m.load_average_end}); Chromium ${m.chromium}; Node ${m.node}; ${m.date.slice(0, 10)}`)}</text>`);
  // main legend
  const entries = ['native', 'wasm', 'peer'];
  const ew = 230, lx = W / 2 - (entries.length * ew) / 2;
  entries.forEach((k, i) => out.push(legendEntry(k, lx + i * ew, 72)));

  PANELS.forEach((panel, i) => {
    const px = left + (i % cols) * pw, py = top + Math.floor(i / cols) * ph;
    const ml = 66, mr = 16, mt = 30, mb = 48;
    const x0 = px + ml, x1 = px + pw - mr, y0 = py + mt, y1 = py + ph - mb;
    // series: [colorKey, contender, stage]
    const series = panel.series.map((s) => (Array.isArray(s) ? s : [s, s, panel.stage]));
    const pts = series.map(([key, c, stage]) => ({
      key,
      points: rows.filter((r) => r[c].stages[stage]).map((r) => {
        const st = r[c].stages[stage];
        return { n: r[c].cells, med: st.median_ms, min: st.min_ms, max: st.max_ms };
      }),
    }));
    const all = pts.flatMap((s) => s.points.flatMap((p) => [p.min, p.max])).filter((v) => v > 0);
    if (panel.goal) all.push(panel.goal);
    const ns = pts.flatMap((s) => s.points.map((p) => p.n));
    if (all.length === 0) return;
    // a little room above and below the data (the goal line included), the bounds on
    // the 1–2–5 steps
    const steps125 = (t, up) => {
      const d = Math.floor(Math.log10(t));
      const c = [1, 2, 5, 10].map((f) => f * 10 ** d);
      return Math.log10(up ? c.find((x) => x >= t * (1 - 1e-9)) : [...c].reverse().find((x) => x <= t * (1 + 1e-9)));
    };
    let lo = steps125(Math.min(...all) / 1.2, false), hi = steps125(Math.max(...all) * 1.2, true);
    if (hi - lo < 1) hi = lo + 1;
    const nlo = Math.log10(Math.min(...ns) / 1.4), nhi = Math.log10(Math.max(...ns) * 1.4);
    const X = (n) => x0 + ((Math.log10(n) - nlo) / (nhi - nlo)) * (x1 - x0);
    const Y = (t) => y1 - ((Math.max(Math.log10(t), lo) - lo) / (hi - lo)) * (y1 - y0);

    out.push(`<g>`);
    out.push(`<text x="${(x0 + x1) / 2}" y="${py + 18}" font-size="14" font-weight="bold" text-anchor="middle">${esc(panel.title)}</text>`);
    out.push(`<rect x="${x0}" y="${y0}" width="${x1 - x0}" height="${y1 - y0}" fill="#fcfcfc" stroke="#888"/>`);
    // y grid and ticks: decades labelled; 2 and 5 too when the panel spans few decades
    const few = hi - lo <= 3.1;
    for (let d = Math.floor(lo); d <= Math.ceil(hi); d++) {
      for (const f of [1, 2, 3, 4, 5, 6, 7, 8, 9]) {
        const t = f * 10 ** d, l = Math.log10(t);
        if (l < lo - 1e-9 || l > hi + 1e-9) continue;
        const y = n1(Y(t));
        const edge = Math.abs(l - lo) < 1e-9 || Math.abs(l - hi) < 1e-9;
        const major = f === 1, labelled = major || ((few || edge) && (f === 2 || f === 5));
        out.push(`<line x1="${x0}" y1="${y}" x2="${x1}" y2="${y}" stroke="${major ? '#d0d0d0' : '#eeeeee'}"/>`);
        out.push(`<line x1="${x0 - (major ? 6 : 3)}" y1="${y}" x2="${x0}" y2="${y}" stroke="#555"/>`);
        if (labelled) out.push(`<text x="${x0 - 9}" y="${y + 4}" text-anchor="end" font-size="${major ? 12 : 10.5}" fill="${major ? '#222' : '#666'}">${timeLabel(t)}</text>`);
      }
    }
    // x ticks at the sizes measured (kiretsu's cell counts; the peer's are within 1 %)
    for (const r of rows) {
      const x = n1(X(r.wasm.cells));
      out.push(`<line x1="${x}" y1="${y0}" x2="${x}" y2="${y1}" stroke="#e4e4e4"/>`);
      out.push(`<line x1="${x}" y1="${y1}" x2="${x}" y2="${y1 + 6}" stroke="#555"/>`);
      out.push(`<text x="${x}" y="${y1 + 19}" text-anchor="middle">${cellsLabel(r.wasm.cells)}</text>`);
    }
    out.push(`<text x="${(x0 + x1) / 2}" y="${y1 + 38}" text-anchor="middle" fill="#444">cells</text>`);
    out.push(`<text transform="translate(${px + 14},${(y0 + y1) / 2}) rotate(-90)" text-anchor="middle" fill="#444">time</text>`);
    // reference slope n log n, through the middle of kiretsu native's points
    if (panel.ref === 'nlogn') {
      const ref = pts.find((s) => s.key === 'native')?.points ?? [];
      if (ref.length >= 2) {
        const k = ref.length >> 1;
        const c = ref[k].med / (ref[k].n * Math.log(ref[k].n));
        const a = ref[0].n, b = ref[ref.length - 1].n;
        const f = (n) => c * n * Math.log(n) * 0.55; // shifted below the data to stay clear of it
        out.push(`<line x1="${n1(X(a))}" y1="${n1(Y(f(a)))}" x2="${n1(X(b))}" y2="${n1(Y(f(b)))}" stroke="#777" stroke-width="1.3" stroke-dasharray="3 3"/>`);
        // the label along the line, just below it, half-way
        const [ax, ay, bx2, by2] = [X(a), Y(f(a)), X(b), Y(f(b))];
        const angle = (Math.atan2(by2 - ay, bx2 - ax) * 180) / Math.PI;
        out.push(`<text transform="translate(${n1((ax + bx2) / 2)},${n1((ay + by2) / 2)}) rotate(${n1(angle)})" y="14" text-anchor="middle" fill="#555" font-size="11">reference: ∝ n log n</text>`);
      }
    }
    if (panel.goal) {
      const y = n1(Y(panel.goal));
      out.push(`<line x1="${x0}" y1="${y}" x2="${x1}" y2="${y}" stroke="#c51b7d" stroke-width="1.3" stroke-dasharray="6 3"/>`);
      out.push(`<text x="${x0 + 6}" y="${y - 5}" fill="#c51b7d" font-size="11">goal: ≤ 1 ms at 256k</text>`);
    }
    // the series
    for (const s of pts) {
      const c = COLORS[s.key];
      for (const p of s.points) {
        const x = n1(X(p.n));
        out.push(`<line x1="${x}" y1="${n1(Y(p.min))}" x2="${x}" y2="${n1(Y(p.max))}" stroke="${c.stroke}" stroke-width="1.2" opacity="0.7"/>`);
      }
      const d = s.points.map((p, j) => `${j ? 'L' : 'M'}${n1(X(p.n))},${n1(Y(p.med))}`).join(' ');
      out.push(`<path d="${d}" fill="none" stroke="${c.stroke}" stroke-width="2.2" stroke-dasharray="${c.dash}"/>`);
      for (const p of s.points) out.push(marker(c.marker, X(p.n), Y(p.med), c.stroke));
    }
    if (panel.legend) {
      // bottom right: the lines rise to the right, so that corner is free
      const bh = series.length * 18 + 8;
      const bx = x1 - 230, by = y1 - bh - 8;
      out.push(`<rect x="${bx}" y="${by}" width="222" height="${bh}" fill="#fff" stroke="#bbb" opacity="0.95"/>`);
      series.forEach(([key, c, stage], j) => {
        const name = stage === 'pattern' ? (c === 'wasm' ? 'kiretsu wasm: pattern' : 'JS peer: both (pattern)') : COLORS[key].name;
        const e = COLORS[key];
        const y = by + 14 + j * 18;
        out.push(`<line x1="${bx + 6}" y1="${y}" x2="${bx + 36}" y2="${y}" stroke="${e.stroke}" stroke-width="2.2" stroke-dasharray="${e.dash}"/>`);
        out.push(marker(e.marker, bx + 21, y, e.stroke));
        out.push(`<text x="${bx + 44}" y="${y + 4}" font-size="11.5">${esc(name)}</text>`);
      });
    }
    out.push(`</g>`);
  });
  out.push(`<text x="${W / 2}" y="${H - 12}" text-anchor="middle" fill="#555" font-size="11.5">Same job for every contender: square, cell size 10, model A, α = β = γ = 1, strike at the top centre, downward, unlimited reach, Δd = 10. Figures in docs/bench/results.md.</text>`);
  out.push('</svg>');
  return out.join('\n') + '\n';
}
