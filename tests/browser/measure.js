// The browser half of tests/browser/check_pages.py: loads every page and SVG named in
// window.PAGES into an iframe, one after the other, measures it through the DOM as Chromium
// laid it out, and writes one JSON report into <pre id="result"> for --dump-dom to print.
// Coordinates are CSS px of the iframe's viewport. What is checked (and why) is in
// check_pages.py; this file only measures and reports problems, one object each.
'use strict';

const TOL = 0.5;  // px: boxes may touch; anything beyond half a pixel is visible

function rectOf(r) { return {l: r.left, t: r.top, r: r.right, b: r.bottom}; }
function inside(a, outer, tol) {
  return a.l >= outer.l - tol && a.r <= outer.r + tol && a.t >= outer.t - tol &&
         a.b <= outer.b + tol;
}
function overlap(a, b, tol) {
  return Math.min(a.r, b.r) - Math.max(a.l, b.l) > tol &&
         Math.min(a.b, b.b) - Math.max(a.t, b.t) > tol;
}
function fmt(r) {
  return '[' + [r.l, r.t, r.r, r.b].map((v) => v.toFixed(1)).join(',') + ']';
}
function textOf(el) { return (el.textContent || '').trim(); }

// The clip rectangle of a <g clip-path="url(#id)"> in viewport px.
function clipRect(doc, g) {
  const m = /url\(#([^)]+)\)/.exec(g.getAttribute('clip-path') || '');
  if (!m) return null;
  const cp = doc.getElementById(m[1]);
  const rect = cp && cp.querySelector('rect');
  if (!rect) return null;
  const ctm = g.getScreenCTM();
  const x = +rect.getAttribute('x'), y = +rect.getAttribute('y');
  const w = +rect.getAttribute('width'), h = +rect.getAttribute('height');
  const p0 = new DOMPoint(x, y).matrixTransform(ctm);
  const p1 = new DOMPoint(x + w, y + h).matrixTransform(ctm);
  return {l: Math.min(p0.x, p1.x), t: Math.min(p0.y, p1.y), r: Math.max(p0.x, p1.x),
          b: Math.max(p0.y, p1.y)};
}

// Points along a drawn data element (viewport px), about every 2 px of its outline.
function samples(el) {
  const ctm = el.getScreenCTM();
  const pts = [];
  const tag = el.tagName.toLowerCase();
  if (tag === 'circle') {
    const cx = +el.getAttribute('cx'), cy = +el.getAttribute('cy');
    pts.push(new DOMPoint(cx, cy).matrixTransform(ctm));
    return pts;
  }
  if (typeof el.getTotalLength !== 'function') return pts;
  const len = el.getTotalLength();
  const n = Math.min(4000, Math.max(1, Math.ceil(len / 2)));
  for (let k = 0; k <= n; ++k) {
    const p = el.getPointAtLength(len * k / n);
    pts.push(new DOMPoint(p.x, p.y).matrixTransform(ctm));
  }
  return pts;
}

function fillOf(el) {
  const f = el.getAttribute('fill');
  return f && f !== 'none' ? f : null;
}

function isLegendBox(el) {
  return el.tagName.toLowerCase() === 'rect' &&
         (el.getAttribute('class') === 'legend' ||
          (el.getAttribute('fill') === 'white' && el.getAttribute('stroke') === '#999999'));
}

// One top-level <svg> (a figure; a grid's nested <svg>s are its sub-figures).
function checkSvg(doc, svg, problems) {
  const root = rectOf(svg.getBoundingClientRect());
  const texts = [];
  for (const t of svg.querySelectorAll('text')) {
    if (!textOf(t)) continue;
    const box = rectOf(t.getBoundingClientRect());
    texts.push({el: t, box: box, s: textOf(t)});
    const own = rectOf(t.closest('svg').getBoundingClientRect());
    if (!inside(box, root, TOL) || !inside(box, own, TOL)) {
      problems.push({kind: 'text outside its SVG',
                     detail: '"' + textOf(t) + '" ' + fmt(box) + ' not in ' + fmt(own)});
    }
  }
  for (let i = 0; i < texts.length; ++i) {
    for (let j = i + 1; j < texts.length; ++j) {
      if (overlap(texts[i].box, texts[j].box, TOL)) {
        problems.push({kind: 'texts overlap',
                       detail: '"' + texts[i].s + '" ' + fmt(texts[i].box) + ' and "' +
                               texts[j].s + '" ' + fmt(texts[j].box)});
      }
    }
  }
  // The data: everything drawn inside a panel's clip group except reference lines (<line>)
  // and heat-map cells (<rect>); a point counts where it is visible, inside the clip.
  const visible = [];
  const markers = [];
  for (const g of svg.querySelectorAll('g[clip-path]')) {
    const clip = clipRect(doc, g);
    if (!clip) continue;
    // Rects of one size drawn 50 times or more tile a map (heat-map cells, an event
    // display's pads): cells, not markers of a series.
    const sizes = new Map();
    for (const r of g.querySelectorAll('rect')) {
      const k = r.getAttribute('width') + 'x' + r.getAttribute('height');
      sizes.set(k, (sizes.get(k) || 0) + 1);
    }
    const isCell = (el) => el.tagName.toLowerCase() === 'rect' &&
        sizes.get(el.getAttribute('width') + 'x' + el.getAttribute('height')) >= 50;
    for (const el of g.querySelectorAll('path, circle, polyline, rect')) {
      const box = rectOf(el.getBoundingClientRect());
      const w = box.r - box.l, h = box.b - box.t;
      if (w <= 0 && h <= 0) continue;
      // Small filled shapes are markers.
      if (fillOf(el) && w <= 16 && h <= 16 && !isCell(el)) {
        markers.push({c: [(box.l + box.r) / 2, (box.t + box.b) / 2], fill: fillOf(el),
                      w: w, h: h, shape: el.tagName + Math.round(w) + 'x' + Math.round(h)});
      }
      if (el.tagName.toLowerCase() === 'rect') continue;
      if (!inside(box, clip, 1.0)) {
        problems.push({kind: 'data leaves its frame (cut by the clip)',
                       detail: '<' + el.tagName + '> ' + fmt(box) + ' beyond frame ' +
                               fmt(clip)});
      }
      for (const p of samples(el)) {
        if (p.x >= clip.l && p.x <= clip.r && p.y >= clip.t && p.y <= clip.b) visible.push(p);
      }
    }
  }
  const legends = [];
  for (const r of svg.querySelectorAll('rect')) {
    if (isLegendBox(r)) legends.push(rectOf(r.getBoundingClientRect()));
  }
  const covered = (box) => {
    let n = 0;
    for (const p of visible) {
      if (p.x > box.l + 1 && p.x < box.r - 1 && p.y > box.t + 1 && p.y < box.b - 1) ++n;
    }
    return n;
  };
  for (const box of legends) {
    const n = covered(box);
    if (n > 0) {
      problems.push({kind: 'legend covers data', detail: 'legend ' + fmt(box) + ' covers ' + n +
                                                         ' sampled data points'});
    }
  }
  for (const t of texts) {
    if (legends.some((b) => inside(t.box, b, TOL))) continue;
    const n = covered(t.box);
    if (n > 0) {
      problems.push({kind: 'text covers data',
                     detail: '"' + t.s + '" ' + fmt(t.box) + ' covers ' + n +
                             ' sampled data points'});
    }
  }
  // Markers of different colours and shapes, of similar sizes, on the same spot: one series
  // hides another (markers of one shape and size, e.g. the hits of an event display's
  // projection, tile a map and may coincide). Bucketed by position (a heat map has thousands of cells).
  const buckets = new Map();
  for (const m of markers) {
    const key = Math.round(m.c[0] / 4) + ',' + Math.round(m.c[1] / 4);
    if (!buckets.has(key)) buckets.set(key, []);
    buckets.get(key).push(m);
  }
  for (const a of markers) {
    const bx = Math.round(a.c[0] / 4), by = Math.round(a.c[1] / 4);
    for (let dx = -1; dx <= 1; ++dx) {
      for (let dy = -1; dy <= 1; ++dy) {
        for (const b of buckets.get((bx + dx) + ',' + (by + dy)) || []) {
          if (b === a || a.fill === b.fill || a.fill > b.fill || a.shape === b.shape) continue;
          // A marker of twice the area or more over a small one marks it (an accepted peak
          // over a candidate): a highlight, not a second series.
          const area = (m) => m.w * m.h;
          if (Math.max(area(a), area(b)) >= 2 * Math.min(area(a), area(b))) continue;
          const d = Math.hypot(a.c[0] - b.c[0], a.c[1] - b.c[1]);
          if (d < 0.25 * Math.max(a.w, a.h, b.w, b.h)) {
            problems.push({kind: 'markers hide each other',
                           detail: a.fill + ' and ' + b.fill + ' at (' + a.c[0].toFixed(1) +
                                   ',' + a.c[1].toFixed(1) + ')'});
          }
        }
      }
    }
  }
}

// A table cell holding a value with its errors ("v ± stat ± syst") must stay on one line.
function checkTables(doc, problems) {
  for (const cell of doc.querySelectorAll('td, th')) {
    const s = textOf(cell);
    if (s.indexOf('±') < 0) continue;
    const range = doc.createRange();
    range.selectNodeContents(cell);
    const tops = new Set();
    for (const r of range.getClientRects()) {
      if (r.width > 0) tops.add(Math.round(r.top));
    }
    if (tops.size > 1) {
      problems.push({kind: 'table cell wraps', detail: '"' + s + '" on ' + tops.size + ' lines'});
    }
  }
}

function measure(doc) {
  const problems = [];
  const svgs = [];
  if (doc.documentElement.tagName.toLowerCase() === 'svg') {
    svgs.push(doc.documentElement);
  } else {
    for (const s of doc.querySelectorAll('svg')) {
      if (!s.parentElement.closest('svg')) svgs.push(s);
    }
  }
  for (const s of svgs) checkSvg(doc, s, problems);
  const images = [];
  for (const img of doc.querySelectorAll('img')) {
    images.push(img.currentSrc || img.src);
    if (!img.complete || img.naturalWidth === 0) {
      problems.push({kind: 'image does not load', detail: img.getAttribute('src')});
    }
  }
  const links = [];
  for (const a of doc.querySelectorAll('a[href]')) links.push(a.href);
  const ids = [];
  for (const e of doc.querySelectorAll('[id], a[name]')) ids.push(e.id || e.getAttribute('name'));
  if (doc.documentElement.tagName.toLowerCase() !== 'svg') checkTables(doc, problems);
  return {problems: problems, links: links, ids: ids, images: images, figures: svgs.length};
}

function run() {
  const frame = document.getElementById('frame');
  const results = {};
  let k = 0;
  const next = () => {
    if (k >= window.PAGES.length) {
      document.getElementById('result').textContent = JSON.stringify(results);
      return;
    }
    const url = window.PAGES[k++];
    frame.onload = () => {
      // A task after load: the layout is final (requestAnimationFrame does not run under
      // --virtual-time-budget).
      setTimeout(() => {
        let r;
        try {
          r = measure(frame.contentDocument);
        } catch (e) {
          r = {problems: [{kind: 'page cannot be measured', detail: String(e)}], links: [],
               ids: [], images: [], figures: 0};
        }
        results[url] = r;
        next();
      }, 20);
    };
    frame.src = url;
  };
  next();
}
window.addEventListener('load', run);
