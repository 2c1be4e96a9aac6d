// The HTML pages' stylesheet and script, inline in every page (they work offline, from any
// folder). The script sorts tables, draws the trajectory overview and opens a run's detail; it
// uses nothing but the DOM.
#include "src/html/page_assets.h"

namespace bench {

const char* reportCss() {
  return R"CSS(
:root{--fg:#1d2330;--muted:#5b6475;--line:#d8dce3;--bg:#fff;--band:#f5f7fa;--bad:#b3261e;--warn:#8a5a00;--good:#0b6b3a}
*{box-sizing:border-box}
body{margin:0;font:14px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;color:var(--fg);background:var(--bg)}
header{position:sticky;top:0;z-index:2;background:#243044;color:#fff;padding:.5em 1.2em;display:flex;gap:2em;align-items:baseline}
header h1{font-size:1.15em;margin:0}
header a{color:#cfe0ff;margin-right:1em;text-decoration:none}
main{padding:0 1.2em 2em;max-width:1500px}
h2{margin-top:1.6em;border-bottom:2px solid var(--line);padding-bottom:.2em}
h3{margin:1.4em 0 .4em;font-size:1.02em}
table{border-collapse:collapse;margin:.3em 0 1em;font-variant-numeric:tabular-nums}
th,td{border-bottom:1px solid var(--line);padding:.25em .7em;text-align:right;white-space:nowrap}
th:first-child,td:first-child{text-align:left}
#overview-table td:nth-child(2),#overview-table th:nth-child(2),#runs-table td:nth-child(2),#runs-table th:nth-child(2){text-align:left}
thead th{background:var(--band);position:relative}
table.sortable thead th{cursor:pointer;user-select:none}
table.sortable thead th::after{content:" \2195";color:#9aa3b2;font-size:.8em}
th[aria-sort=ascending]::after{content:" \25B2"!important;color:var(--fg)!important}
th[aria-sort=descending]::after{content:" \25BC"!important;color:var(--fg)!important}
td.best strong{color:var(--good)}
td.failed{color:var(--bad);font-weight:600;cursor:help}
tr.step td{background:#fdecea}
p.unstable{color:var(--warn)}
td.changes{text-align:left;white-space:normal;max-width:40em;color:var(--muted)}
td.diverged{background:#fff4dc;cursor:help}
td.partial{background:#eef2ff;cursor:help}
td.unranked{cursor:help}
.unranked-mark{color:#666;font-size:.85em}
small.frames{color:#555}
td.na{color:var(--muted)}
.tag{font-size:.75em;font-weight:700;color:var(--warn);border:1px solid var(--warn);border-radius:3px;padding:0 .25em}
small.ci{color:var(--muted)}
.sr{position:absolute;left:-9999px}
.note{color:var(--muted);max-width:70em}
tr.run{cursor:pointer}
tr.run:hover,tr.run.selected{background:#eaf1ff}
#run-detail{border:1px solid var(--line);border-radius:6px;padding:.8em 1.2em;margin:1em 0;background:#fcfcfd}
#run-detail pre{background:#0f1420;color:#d7dde8;padding:.7em;overflow:auto;max-height:22em;font-size:12px}
.plots,.cols{display:flex;flex-wrap:wrap;gap:1.2em 2.5em;align-items:flex-start}
.plot{border:1px solid var(--line);border-radius:4px;background:#fff}
.plot text{font-size:11px;fill:var(--muted)}
.plot .gt{fill:none;stroke:#222;stroke-width:2;stroke-dasharray:5 3}
.plot .series{fill:none;stroke-width:1.6}
.plot rect.bar{fill:#5b8def}
.problems{border-left:4px solid var(--bad);padding-left:1em}
dl{display:grid;grid-template-columns:max-content 1fr;gap:.2em 1.2em}
dt{font-weight:600}
dd{margin:0;font-family:ui-monospace,"DejaVu Sans Mono",monospace;font-size:12px;word-break:break-all}
footer{color:var(--muted);padding:1em 1.2em;border-top:1px solid var(--line)}
)CSS";
}

const char* reportScript() {
  return R"JS(
(function () {
  'use strict';
  var holder = document.getElementById('bench-data');  // the report's runs; other pages have none
  var data = holder ? JSON.parse(holder.textContent) : { runs: [], link_prefix: '' };
  var NS = 'http://www.w3.org/2000/svg';
  var COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#17becf', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22'];

  // --- sortable tables: numbers (data-v) in order, cells without a number always last ---------
  function keyOf(td) {
    var v = td ? td.getAttribute('data-v') : null;
    if (v !== null && v !== '' && isFinite(Number(v))) return { n: Number(v) };
    return { s: td ? td.textContent.trim() : '' };
  }
  function sortBy(th) {
    var table = th.closest('table');
    var col = Array.prototype.indexOf.call(th.parentNode.children, th);
    var dir = th.getAttribute('aria-sort') === 'ascending' ? 'descending' : 'ascending';
    Array.prototype.forEach.call(table.querySelectorAll('thead th'), function (h) { h.removeAttribute('aria-sort'); });
    th.setAttribute('aria-sort', dir);
    var sign = dir === 'ascending' ? 1 : -1;
    var body = table.tBodies[0];
    var rows = Array.prototype.slice.call(body.rows);
    rows.sort(function (a, b) {
      var x = keyOf(a.cells[col]), y = keyOf(b.cells[col]);
      var xn = 'n' in x, yn = 'n' in y;
      if (xn && yn) return sign * (x.n - y.n);
      if (xn !== yn) return xn ? -1 : 1;
      return sign * x.s.localeCompare(y.s);
    });
    rows.forEach(function (r) { body.appendChild(r); });
  }
  Array.prototype.forEach.call(document.querySelectorAll('table.sortable thead th'), function (th) {
    th.addEventListener('click', function () { sortBy(th); });
  });

  // --- SVG plots ---------------------------------------------------------------------------
  function el(name, attrs, parent) {
    var e = document.createElementNS(NS, name);
    Object.keys(attrs || {}).forEach(function (k) { e.setAttribute(k, attrs[k]); });
    if (parent) parent.appendChild(e);
    return e;
  }
  function text(parent, x, y, s, anchor) {
    var t = el('text', { x: x, y: y, 'text-anchor': anchor || 'start' }, parent);
    t.textContent = s;
    return t;
  }
  function bounds(series) {
    var b = { x0: Infinity, x1: -Infinity, y0: Infinity, y1: -Infinity };
    series.forEach(function (s) {
      s.pts.forEach(function (p) {
        b.x0 = Math.min(b.x0, p[0]); b.x1 = Math.max(b.x1, p[0]);
        b.y0 = Math.min(b.y0, p[1]); b.y1 = Math.max(b.y1, p[1]);
      });
    });
    if (!isFinite(b.x0)) b = { x0: 0, x1: 1, y0: 0, y1: 1 };
    if (b.x1 - b.x0 < 1e-12) { b.x0 -= 0.5; b.x1 += 0.5; }
    if (b.y1 - b.y0 < 1e-12) { b.y0 -= 0.5; b.y1 += 0.5; }
    return b;
  }
  function fmt(v) { return Math.abs(v) >= 100 ? v.toFixed(0) : Math.abs(v) >= 1 ? v.toFixed(2) : v.toPrecision(2); }
  // series: [{pts: [[x, y], ...], cls, color, label}]; equal: same scale on both axes (top views).
  function linePlot(series, o) {
    var W = o.w || 420, H = o.h || 300, m = { l: 52, r: 10, t: 22, b: 34 };
    var svg = el('svg', { class: 'plot', width: W, height: H, viewBox: '0 0 ' + W + ' ' + H, role: 'img' });
    var b = bounds(series), pw = W - m.l - m.r, ph = H - m.t - m.b;
    var sx = pw / (b.x1 - b.x0), sy = ph / (b.y1 - b.y0);
    if (o.equal) {  // one scale on both axes, the data centred: the axis labels stay true
      var k = Math.min(sx, sy), cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
      b = { x0: cx - pw / (2 * k), x1: cx + pw / (2 * k), y0: cy - ph / (2 * k), y1: cy + ph / (2 * k) };
      sx = sy = k;
    }
    if (o.zeroY) { b.y0 = Math.min(0, b.y0); sy = ph / (b.y1 - b.y0); }
    function X(v) { return m.l + (v - b.x0) * sx; }
    function Y(v) { return H - m.b - (v - b.y0) * sy; }
    el('rect', { x: m.l, y: m.t, width: pw, height: ph, fill: 'none', stroke: '#d8dce3' }, svg);
    series.forEach(function (s) {
      var pts = s.pts.map(function (p) { return X(p[0]).toFixed(1) + ',' + Y(p[1]).toFixed(1); }).join(' ');
      var pl = el('polyline', { points: pts, class: s.cls || 'series' }, svg);
      if (s.color) pl.setAttribute('stroke', s.color);
    });
    text(svg, m.l, 14, o.title || '');
    text(svg, m.l, H - m.b + 14, fmt(b.x0)); text(svg, m.l + pw, H - m.b + 14, fmt(b.x1), 'end');
    text(svg, m.l - 4, H - m.b, fmt(b.y0), 'end'); text(svg, m.l - 4, m.t + 10, fmt(b.y1), 'end');
    text(svg, m.l + pw / 2, H - 6, o.xlabel || '', 'middle');
    var yl = text(svg, 12, m.t + ph / 2, o.ylabel || '', 'middle');
    yl.setAttribute('transform', 'rotate(-90 12 ' + (m.t + ph / 2) + ')');
    var ly = m.t + 14;
    series.forEach(function (s) {
      if (!s.label) return;
      var t = text(svg, m.l + pw - 6, ly, s.label, 'end');
      t.setAttribute('style', 'fill:' + (s.color || '#222'));
      ly += 13;
    });
    return svg;
  }
  function histogram(edges, counts, title) {
    var W = 420, H = 300, m = { l: 52, r: 10, t: 22, b: 34 };
    var svg = el('svg', { class: 'plot', width: W, height: H, viewBox: '0 0 ' + W + ' ' + H, role: 'img' });
    var n = Math.min(counts.length, edges.length - 1), max = 1, pw = W - m.l - m.r, ph = H - m.t - m.b;
    for (var i = 0; i < n; ++i) max = Math.max(max, counts[i]);
    var x0 = edges[0], x1 = edges[n] > edges[0] ? edges[n] : edges[0] + 1;
    for (var k = 0; k < n; ++k) {
      var h = counts[k] / max * ph;
      el('rect', { class: 'bar', x: m.l + (edges[k] - x0) / (x1 - x0) * pw, y: H - m.b - h,
                   width: Math.max(0.5, (edges[k + 1] - edges[k]) / (x1 - x0) * pw - 0.5), height: h }, svg);
    }
    el('rect', { x: m.l, y: m.t, width: pw, height: ph, fill: 'none', stroke: '#d8dce3' }, svg);
    text(svg, m.l, 14, title);
    text(svg, m.l, H - m.b + 14, fmt(x0)); text(svg, m.l + pw, H - m.b + 14, fmt(x1), 'end');
    text(svg, m.l - 4, m.t + 10, String(max), 'end');
    text(svg, m.l + pw / 2, H - 6, 'distance (m)', 'middle');
    return svg;
  }

  // --- trajectory overview: per dataset, every pipeline's first successful run over the ground truth
  function overview() {
    var box = document.getElementById('trajectories');
    if (!box) return;
    var byDataset = {}, order = [];
    data.runs.forEach(function (r) {
      if (!r.top) return;
      if (!byDataset[r.dataset]) { byDataset[r.dataset] = { gt: null, series: [], seen: {} }; order.push(r.dataset); }
      var d = byDataset[r.dataset];
      if (d.seen[r.pipeline]) return;
      d.seen[r.pipeline] = true;
      if (!d.gt || r.top.gt.length > d.gt.pts.length) d.gt = { pts: r.top.gt, cls: 'gt', label: 'ground truth', axes: r.top.axes };
      d.series.push({ pts: r.top.est, color: COLORS[d.series.length % COLORS.length], label: r.pipeline });
    });
    if (!order.length) return;
    var h = document.createElement('h3');
    h.textContent = 'Trajectories seen from above (aligned, first successful repeat)';
    box.appendChild(h);
    var plots = document.createElement('div');
    plots.className = 'plots';
    order.forEach(function (name) {
      var d = byDataset[name];
      plots.appendChild(linePlot([d.gt].concat(d.series), { title: name, equal: true, xlabel: d.gt.axes[0] + ' (m)', ylabel: d.gt.axes[1] + ' (m)' }));
    });
    box.appendChild(plots);
  }

  // --- one run's detail ----------------------------------------------------------------------
  function add(parent, tag, textContent, cls) {
    var e = document.createElement(tag);
    if (textContent !== undefined) e.textContent = textContent;
    if (cls) e.className = cls;
    parent.appendChild(e);
    return e;
  }
  function showRun(i) {
    var r = data.runs[i], box = document.getElementById('run-detail');
    Array.prototype.forEach.call(document.querySelectorAll('tr.run.selected'), function (t) { t.classList.remove('selected'); });
    var row = document.querySelector('tr.run[data-run="' + i + '"]');
    if (row) row.classList.add('selected');
    box.textContent = '';
    box.hidden = false;
    add(box, 'h3', r.dataset + ' / ' + r.pipeline + ' / repeat ' + r.repeat + ' \u2014 ' + r.status + (r.diverged ? ' (diverged)' : '') + (r.partial ? ' (partial)' : ''));
    if (r.error) add(box, 'p', r.error, 'failed');
    if (r.diverged) add(box, 'p', 'Diverged: ' + r.diverged, 'diverged');
    if (r.partial) add(box, 'p', 'Partial: ' + r.partial, 'partial');
    if (r.plot_error) add(box, 'p', 'No plots: ' + r.plot_error, 'note');
    var plots = add(box, 'div', undefined, 'plots');
    if (r.top) {
      plots.appendChild(linePlot([{ pts: r.top.gt, cls: 'gt', label: 'ground truth' }, { pts: r.top.est, color: COLORS[0], label: r.pipeline }],
        { title: 'top view (aligned)', equal: true, xlabel: r.top.axes[0] + ' (m)', ylabel: r.top.axes[1] + ' (m)' }));
    }
    if (r.pos_error) {
      var pts = r.pos_error.t.map(function (t, k) { return [t, r.pos_error.e[k]]; });
      plots.appendChild(linePlot([{ pts: pts, color: COLORS[1] }],
        { title: 'position error after alignment', zeroY: true, xlabel: 'time (' + r.pos_error.time_unit + ')', ylabel: 'error (m)' }));
    }
    if (r.c2m) plots.appendChild(histogram(r.c2m.edges, r.c2m.counts, 'C2M: points per |distance| to the mesh'));
    var cols = add(box, 'div', undefined, 'cols');
    if (r.figures && r.figures.length) {
      var fc = add(cols, 'div');
      add(fc, 'h4', 'Figures');
      var t = add(fc, 'table', undefined, 'figures');
      r.figures.forEach(function (f) { var tr = add(t, 'tr'); add(tr, 'td', f[1]); add(tr, 'td', f[2]); });  // [key, heading, text]
    }
    if (r.stages && r.stages.length) {
      var sc = add(cols, 'div');
      add(sc, 'h4', 'Stage times (s)');
      var st = add(sc, 'table', undefined, 'stages');
      r.stages.forEach(function (x) { var tr = add(st, 'tr'); add(tr, 'td', x[0]); add(tr, 'td', String(x[1])); });
    }
    if (r.files && r.files.length) {
      var lc = add(cols, 'div');
      add(lc, 'h4', 'Files');
      var ul = add(lc, 'ul');
      r.files.forEach(function (f) {
        var a = add(add(ul, 'li'), 'a', f);
        a.href = data.link_prefix + r.dir + '/' + f;
      });
    }
    if (r.log) { add(box, 'h4', 'Log (tail)'); add(box, 'pre', r.log); }
    box.scrollIntoView({ block: 'nearest' });
  }
  Array.prototype.forEach.call(document.querySelectorAll('tr.run'), function (tr) {
    var i = Number(tr.getAttribute('data-run'));
    tr.addEventListener('click', function () { showRun(i); });
    tr.addEventListener('keydown', function (e) { if (e.key === 'Enter') showRun(i); });
  });
  overview();
  document.body.setAttribute('data-ready', '1');
})();
)JS";
}

}  // namespace bench
