#!/usr/bin/env python3
"""Opens generated pages and SVG figures in headless Chromium and checks them as a reader sees
them (issue 34, part 4). Through the DOM of the laid-out page (measure.js) it asserts that

  - every text box lies inside its SVG (titles, tick and axis labels, notes, legends);
  - no two text boxes of a figure overlap;
  - no legend box and no text covers a data point (sampled every 2 px along every path,
    marker and curve drawn inside a panel's frame);
  - no data element leaves its frame (drawn beyond the clip, i.e. cut silently);
  - no two markers of different colours sit on the same spot (one series hiding another);
  - no table cell holding "v ± err" wraps onto a second line;
  - every image loads and every link resolves (a local file, and its #fragment if any).

Usage: check_pages.py [--chromium=PATH] [--list] TARGET...
  TARGET: a directory (every *.html and *.svg below it) or a file.
Prints one line per problem ("file: kind: detail"), a count per kind, and exits 1 when there is
any problem, 2 when Chromium cannot be run.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import urllib.parse
from collections import Counter

HERE = os.path.dirname(os.path.abspath(__file__))
# Pages per Chromium run: enough to amortise its start-up, few enough to keep its memory low.
BATCH = 60


def collect(targets):
    files = []
    for t in targets:
        if os.path.isdir(t):
            for d, dirs, names in os.walk(t):
                dirs.sort()
                for n in sorted(names):
                    if n.endswith(('.html', '.svg')):
                        files.append(os.path.abspath(os.path.join(d, n)))
        elif os.path.isfile(t):
            files.append(os.path.abspath(t))
        else:
            raise SystemExit(f'check_pages: error: {t}: no such file or directory')
    return files


def harness(pages, scratch):
    """The harness page: one iframe, the list of pages, measure.js."""
    path = os.path.join(scratch, 'harness.html')
    with open(os.path.join(HERE, 'measure.js'), encoding='utf-8') as f:
        script = f.read()
    urls = ['file://' + urllib.parse.quote(p) for p in pages]
    with open(path, 'w', encoding='utf-8') as f:
        f.write('<!DOCTYPE html><html><head><meta charset="utf-8"><style>'
                'body{margin:0}iframe{border:0;width:1300px;height:1800px}</style></head>'
                '<body><pre id="result"></pre><iframe id="frame"></iframe><script>'
                'window.PAGES=' + json.dumps(urls) + ';\n' + script +
                '</script></body></html>\n')
    return path


def run_chromium(chromium, page, scratch):
    profile = os.path.join(scratch, 'profile')
    cmd = [chromium, '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic',
           '--no-first-run', '--disable-background-networking', '--disable-component-update',
           '--disable-sync', '--allow-file-access-from-files', '--hide-scrollbars',
           '--user-data-dir=' + profile, '--window-size=1320,1820',
           '--virtual-time-budget=600000', '--dump-dom', 'file://' + urllib.parse.quote(page)]
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=600)
    m = re.search(r'<pre id="result">(.*?)</pre>', out.stdout.decode('utf-8', 'replace'), re.S)
    if not m or not m.group(1).strip():
        sys.stderr.write(out.stderr.decode('utf-8', 'replace')[-2000:])
        raise SystemExit('check_pages: error: Chromium returned no measurements '
                         f'(exit code {out.returncode})')
    text = (m.group(1).replace('&lt;', '<').replace('&gt;', '>').replace('&quot;', '"')
            .replace('&amp;', '&'))
    return json.loads(text)


def ids_of(path, cache):
    if path not in cache:
        try:
            with open(path, encoding='utf-8', errors='replace') as f:
                s = f.read()
        except OSError:
            s = ''
        cache[path] = set(re.findall(r'\b(?:id|name)="([^"]+)"', s))
    return cache[path]


def link_problems(page, links, ids_cache):
    problems = []
    for href in links:
        u = urllib.parse.urlparse(href)
        if u.scheme != 'file':
            problems.append(('link leaves the output (cannot be checked offline)', href))
            continue
        target = urllib.parse.unquote(u.path)
        if not os.path.exists(target):
            problems.append(('link does not resolve', href))
        elif u.fragment and os.path.isfile(target) and u.fragment not in ids_of(target, ids_cache):
            problems.append(('link fragment missing', href))
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--chromium', default=os.environ.get('CHROMIUM', '/usr/bin/chromium'))
    ap.add_argument('--list', action='store_true', help='print each page checked')
    ap.add_argument('targets', nargs='+')
    args = ap.parse_args()
    if not shutil.which(args.chromium):
        print(f'check_pages: error: {args.chromium}: Chromium not found (./dev installs it)')
        return 2
    pages = collect(args.targets)
    if not pages:
        print('check_pages: error: no .html or .svg file under ' + ' '.join(args.targets))
        return 1
    results = {}
    with tempfile.TemporaryDirectory(prefix='sdhcal-browser-') as scratch:
        for b in range(0, len(pages), BATCH):
            batch = pages[b:b + BATCH]
            results.update(run_chromium(args.chromium, harness(batch, scratch), scratch))
    problems = []
    ids_cache = {}
    figures = 0
    for p in pages:
        r = results.get('file://' + urllib.parse.quote(p))
        if r is None:
            problems.append((p, 'page not measured', ''))
            continue
        figures += r['figures']
        for q in r['problems']:
            problems.append((p, q['kind'], q['detail']))
        for kind, detail in link_problems(p, r['links'], ids_cache):
            problems.append((p, kind, detail))
        if args.list:
            print(f'checked {p}: {r["figures"]} figures, {len(r["links"])} links, '
                  f'{len(r["images"])} images')
    root = os.path.commonpath(pages) if len(pages) > 1 else os.path.dirname(pages[0])
    for p, kind, detail in problems:
        print(f'{os.path.relpath(p, root)}: {kind}: {detail}')
    print(f'check_pages: {len(pages)} pages and SVG files, {figures} figures, under {root}')
    if problems:
        for kind, n in sorted(Counter(k for _, k, _ in problems).items()):
            print(f'  {n:5d}  {kind}')
        print(f'check_pages: FAILED, {len(problems)} problems')
        return 1
    print('check_pages: passed')
    return 0


if __name__ == '__main__':
    sys.exit(main())
