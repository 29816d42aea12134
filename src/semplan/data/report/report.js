const D = JSON.parse(document.getElementById('data').textContent);
const runsById = new Map(D.runs.map(r => [r.id, r]));
const svgNS = 'http://www.w3.org/2000/svg';
function el(tag, attrs, text) { const e = document.createElement(tag); for (const k in attrs || {}) e.setAttribute(k, attrs[k]); if (text !== undefined) e.textContent = text; return e; }
function sv(tag, attrs) { const e = document.createElementNS(svgNS, tag); for (const k in attrs || {}) e.setAttribute(k, attrs[k]); return e; }
function f1(x) { return x === null || x === undefined ? '-' : Number(x).toFixed(1); }
function fp(x) { return x === null || x === undefined ? '-' : Number(x).toPrecision(3); }
function row(tbody, cells) { const tr = el('tr'); cells.forEach(c => tr.appendChild(el('td', {}, c))); tbody.appendChild(tr); return tr; }

document.getElementById('meta').textContent = `exploration ${D.key}, created ${D.created}, scene ${D.scene}, ` +
  `${D.totals.runs} runs` + (D.vary ? `, varying ${D.vary[0]} over ${D.vary[1].join(', ')}` : '') +
  (Object.keys(D.params).length ? `, parameters ${JSON.stringify(D.params)}` : '') +
  (D.keep_trees !== 'all' ? `, task trees kept: ${D.keep_trees}` : '');
document.getElementById('source').textContent = D.source;

// Table 1 beside the paper's
(function () {
  const tb = document.querySelector('#table1 tbody');
  const seen = new Set(D.table1.map(r => r.pattern));
  const pats = D.table1.map(r => r.pattern).concat(Object.keys(D.paper).filter(p => !seen.has(p)));
  const by = Object.fromEntries(D.table1.map(r => [r.pattern, r]));
  for (const p of pats) {
    const r = by[p], q = D.paper[p];
    row(tb, [p, r ? String(r.count) : '0', r ? f1(r.mean) : '-', r ? f1(r.stdev) : '-', r ? f1(r.min) : '-',
             r ? f1(r.max) : '-', q ? String(q[4]) : '-', q ? f1(q[0]) : '-', q ? f1(q[1]) : '-',
             q ? `${f1(q[2])}–${f1(q[3])}` : '-']);
  }
})();

// statistics
(function () {
  const s = document.getElementById('stats'), c = D.contrast;
  const st = Object.entries(D.totals.status).map(([k, n]) => `${n} ${k}`).join(', '), t = D.totals;
  s.appendChild(el('p', {}, t.judged_by === 'request'
    ? `${t.reached} of ${t.runs} runs did what was asked; ${t.scene_goal} reached the scene's goal (${st}).`
    : `${t.reached} of ${t.runs} runs reached the goal (${st}).`));
  if (c && c.a_summary && c.b_summary && c.welch && c.welch.p !== null && c.welch.p !== undefined) {
    s.appendChild(el('p', {id: 'contrast'}, `${c.b} − ${c.a} = ${c.difference >= 0 ? '+' : ''}${f1(c.difference)} m ` +
      `(${c.a}: ${f1(c.a_summary.mean)} m, n = ${c.a_summary.count}; ${c.b}: ${f1(c.b_summary.mean)} m, n = ${c.b_summary.count}). ` +
      `Test: Welch's two-sample t-test (unequal variances), t = ${Number(c.welch.t).toFixed(2)}, p = ${fp(c.welch.p)}. ` +
      `The paper: 3+1 − 2+2 = +2.4 m.`));
  } else {
    s.appendChild(el('p', {id: 'contrast'}, 'The 2+2 against 3+1 comparison needs runs of both patterns (Welch\'s t-test).'));
  }
  if (D.best) s.appendChild(el('p', {}, `Best value of ${D.vary[0]}: ${D.best.value} (mean ${f1(D.best.mean)} m); ` +
      'each value is compared with it by Welch\'s t-test.'));
})();

// distributions: every run's distances as a histogram per group (its width: how many runs), the mean
// as a line, and the sampled runs as points (hover, click)
function strip(target, hists, key) {
  const W = 760, H = 300, L = 50, B = 40, T = 10;
  if (!hists.length) { target.textContent = 'no distances'; return; }
  const lo = hists[0].lo, width = hists[0].width, bins = hists[0].counts.length, hi = lo + width * bins;
  const y = v => T + (H - T - B) * (1 - (v - lo) / (hi - lo));
  const svg = sv('svg', {width: W, height: H, viewBox: `0 0 ${W} ${H}`});
  for (let k = 0; k <= 5; k++) {
    const v = lo + (hi - lo) * k / 5;
    svg.appendChild(sv('line', {x1: L, x2: W - 5, y1: y(v), y2: y(v), stroke: '#eee'}));
    const t = sv('text', {x: L - 6, y: y(v) + 4, 'text-anchor': 'end', 'font-size': 11}); t.textContent = v.toFixed(0); svg.appendChild(t);
  }
  const yl = sv('text', {x: 12, y: H / 2, 'font-size': 11, transform: `rotate(-90 12 ${H / 2})`, 'text-anchor': 'middle'}); yl.textContent = 'distance (m)'; svg.appendChild(yl);
  const band = (W - L - 10) / Math.max(hists.length, 1);
  const most = Math.max(1, ...hists.flatMap(h => h.counts));
  const labels = new Set(hists.map(h => h.label));
  hists.forEach((h, i) => {
    const cx = L + band * (i + 0.5);
    h.counts.forEach((n, b) => {
      if (!n) return;
      const half = band * 0.4 * n / most, top = y(lo + width * (b + 1)), bottom = y(lo + width * b);
      const r = sv('rect', {x: cx - half, y: top, width: 2 * half, height: Math.max(1, bottom - top), fill: '#9cb8dc', class: 'bin'});
      const tt = sv('title'); tt.textContent = `${n} runs at ${(lo + width * b).toFixed(1)}–${(lo + width * (b + 1)).toFixed(1)} m`; r.appendChild(tt);
      svg.appendChild(r);
    });
    svg.appendChild(sv('line', {x1: cx - band * 0.35, x2: cx + band * 0.35, y1: y(h.mean), y2: y(h.mean), stroke: '#333', 'stroke-width': 2}));
    const shown = reached.filter(r => (r[key] || '-') === h.label || (h.label === 'other' && !labels.has(r[key] || '-')));
    shown.forEach((r, j) => {
      if (r.distance === null || (key === 'pattern' && D.vary && r.value !== D.natural)) return;
      const jitter = ((r.seed * 7919 + j * 104729) % 1000) / 1000 - 0.5;
      const c = sv('circle', {cx: cx + jitter * band * 0.6, cy: y(r.distance), r: 3.2, class: 'run', 'data-run': r.id,
                                fill: '#1f4f8f', 'fill-opacity': 0.8});
      const tt = sv('title'); tt.textContent = `run ${r.id}, seed ${r.seed}: ${r.distance.toFixed(2)} m, ${r.pattern || '-'}` +
        (r.value ? `, ${D.vary ? D.vary[0] : ''}=${r.value}` : '') + ` (${r.role})`; c.appendChild(tt);
      c.addEventListener('click', () => choose(r.id));
      svg.appendChild(c);
    });
    const t = sv('text', {x: cx, y: H - B + 16, 'text-anchor': 'middle', 'font-size': 12}); t.textContent = h.label; svg.appendChild(t);
    const n = sv('text', {x: cx, y: H - B + 30, 'text-anchor': 'middle', 'font-size': 10, fill: '#666'}); n.textContent = `n=${h.n}`; svg.appendChild(n);
  });
  target.appendChild(svg);
}
const reached = D.runs.filter(r => r.goal);   // as in Table 1: the runs that set the table (of the sample)
strip(document.getElementById('by-pattern'), D.hist.by_pattern, 'pattern');
if (D.vary) {
  strip(document.getElementById('by-param'), D.hist.by_param, 'value');
  const tb = document.querySelector('#param-table tbody');
  const cbp = Object.fromEntries((D.contrast_by_param || []).map(c => [String(c.value), c]));
  for (const p of D.by_param) {
    const c = cbp[String(p.value)];
    row(tb, [String(p.value), String(p.runs), `${Math.round(100 * p.success_rate)}%`, f1(p.mean), f1(p.stdev),
             p.welch_vs_best ? fp(p.welch_vs_best.p) : '-', c && c.welch ? fp(c.welch.p) : '-']);
  }
} else {
  document.getElementById('param-section').style.display = 'none';
}

// failures, ranked
(function () {
  const tb = document.querySelector('#failures tbody');
  const rowsF = D.failures.escaped.map(([t, n]) => [t, 'escaped the plan', n])
    .concat(D.failures.handled.map(([t, n]) => [t, 'handled inside', n]))
    .sort((a, b) => b[2] - a[2]);
  if (!rowsF.length) row(tb, ['none', '', '0']);
  for (const [t, where, n] of rowsF) row(tb, [t, where, String(n)]);
})();

// the runs in detail
(function () {
  const tb = document.querySelector('#runs tbody');
  for (const r of D.runs) {
    const tr = row(tb, [String(r.id), r.role, String(r.seed), r.value || '-', r.pattern || '-', r.distance === null ? '-' : r.distance.toFixed(2),
                        r.goal ? 'yes' : `${r.goal_satisfied}/${r.goal_total}`, r.failure || '']);
    tr.dataset.run = r.id;
    tr.addEventListener('click', () => choose(r.id));
  }
})();

// the chosen run: its path on the map, its task tree
let treesCache = null;
async function trees() {
  if (treesCache) return treesCache;
  const bytes = Uint8Array.from(atob(D.trees), c => c.charCodeAt(0));
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
  treesCache = await new Response(stream).json();
  return treesCache;
}
function drawMap(run) {
  const box = document.getElementById('map'); box.innerHTML = '';
  const M = D.map, path = D.paths[String(run.id)] || [];
  if (!M) { box.textContent = 'the scene could not be loaded to draw the map'; return; }
  const [x0, y0, x1, y1] = M.room, S = 55, W = (x1 - x0) * S, H = (y1 - y0) * S;
  const X = x => (x - x0) * S, Y = y => (y1 - y) * S;
  const svg = sv('svg', {width: W, height: H, viewBox: `0 0 ${W} ${H}`, id: 'map-svg'});
  for (const [name, a, b, c, d] of M.furniture) {
    svg.appendChild(sv('rect', {x: X(a), y: Y(d), width: (c - a) * S, height: (d - b) * S, fill: '#c8a97e', stroke: '#8d6e4f'}));
    const t = sv('text', {x: X((a + c) / 2), y: Y((b + d) / 2) + 4, 'text-anchor': 'middle', 'font-size': 10}); t.textContent = name; svg.appendChild(t);
  }
  if (path.length) {
    svg.appendChild(sv('polyline', {points: path.map(([x, y]) => `${X(x)},${Y(y)}`).join(' '), fill: 'none', stroke: '#1f5fbf', 'stroke-width': 2}));
    svg.appendChild(sv('circle', {cx: X(path[0][0]), cy: Y(path[0][1]), r: 5, fill: '#2e7d32'}));
    const e = path[path.length - 1]; svg.appendChild(sv('circle', {cx: X(e[0]), cy: Y(e[1]), r: 5, fill: '#c62828'}));
  }
  box.appendChild(svg);
}
function treeNode(n, depth) {
  const [name, status, args, fail, outcome, steps, kind, children] = n;
  const label = document.createDocumentFragment();
  label.appendChild(el('b', {}, name));
  if (args) label.appendChild(document.createTextNode(' ' + args));
  label.appendChild(el('span', {class: status}, ' ' + status));
  if (steps) label.appendChild(el('span', {}, ` ${steps} steps`));
  if (fail) label.appendChild(el('span', {class: 'fail'}, ' ✗ ' + fail));
  if (outcome) label.appendChild(el('span', {class: 'outcome'}, ' → ' + outcome));
  if (!children.length) { const d = el('div', {class: 'leaf'}); d.appendChild(label); return d; }
  const det = el('details', {}); if (depth < 6 || status === 'failed') det.open = true;
  const sum = el('summary'); sum.appendChild(label); det.appendChild(sum);
  for (const c of children) det.appendChild(treeNode(c, depth + 1));
  return det;
}
async function choose(id) {
  const run = runsById.get(id);
  if (!run) return;
  document.querySelectorAll('#runs tr.chosen').forEach(tr => tr.classList.remove('chosen'));
  const tr = document.querySelector(`#runs tr[data-run="${id}"]`); if (tr) tr.classList.add('chosen');
  document.getElementById('run-title').textContent = `run ${run.id}, seed ${run.seed}: ${run.distance === null ? '-' : run.distance.toFixed(2) + ' m'}, ` +
    `tray loads ${run.pattern || '-'}, goal ${run.goal_satisfied}/${run.goal_total}` +
    (run.request_total !== null && run.request_total !== undefined ? `, asked ${run.request_satisfied}/${run.request_total}` : '') + (run.failure ? `, failed: ${run.failure}` : '');
  drawMap(run);
  const box = document.getElementById('tree'); box.textContent = 'unpacking the task tree...';
  const t = (await trees())[String(id)];
  box.innerHTML = '';
  if (t) box.appendChild(treeNode(t, 0)); else box.textContent = 'no task tree stored for this run';
  document.body.dataset.chosen = String(id);
}
if (location.hash === '#selftest') {
  const first = document.querySelector('#runs tbody tr');
  if (first) first.dispatchEvent(new MouseEvent('click', {bubbles: true}));
}

// a study's history and parameter importances (semplan report --study NAME)
(function () {
  const o = D.optimization;
  if (!o) return;
  const s = el('section', {id: 'optimization'});
  s.appendChild(el('h2', {}, `study ${o.study}: ${o.trials} trials, ${o.metric}`));
  s.appendChild(el('p', {}, 'space: ' + o.space.join(' ') + (o.best ? '; best: ' +
    Object.entries(o.best).map(([k, v]) => `${k} = ${typeof v === 'number' ? +v.toFixed(3) : v}`).join(', ') : '')));
  if (o.plot) s.appendChild(el('img', {src: 'data:image/png;base64,' + o.plot, alt: 'the optimization history',
                                       style: 'max-width: 100%'}));
  const t = el('table'), head = el('tr');
  for (const h of ['parameter', 'importance']) head.appendChild(el('th', {}, h));
  t.appendChild(head);
  for (const [k, v] of Object.entries(o.importances || {})) {
    const tr = el('tr'); tr.appendChild(el('td', {}, k)); tr.appendChild(el('td', {}, v.toFixed(3))); t.appendChild(tr);
  }
  s.appendChild(el('p', {}, 'parameter importances (Optuna, over the finished trials):'));
  s.appendChild(t);
  document.body.insertBefore(s, document.body.children[1] || null);
})();
