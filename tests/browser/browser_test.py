#!/usr/bin/env python3
"""The browser tests of CTest (browser.demo, browser.campaign, browser.docs_img): make the pages,
then check them in headless Chromium with check_pages.py.

  --what=demo      `sdhcal demo` (default events and seed, as the README runs it) into
                   BUILD/browser-tests/demo/
  --what=campaign  the small campaign of workflow/config_test.yaml (snakemake --cores 2) into
                   BUILD/browser-tests/campaign/
  --what=docs_img  the committed reports of docs/img/ (the fidelity and run-715480 pages of
                   docs/SIMULATION.md, the raw-data figures of docs/RAW_DAQ.md, the figures of
                   docs/OBSERVABLES.md), as the docs link them

Exits 77 (CTest: skipped) when Chromium is missing: ./dev installs it.
"""

import argparse
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run(cmd, cwd=None):
    print('$ ' + ' '.join(cmd), flush=True)
    done = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    if done.returncode != 0:
        sys.stdout.write(done.stdout.decode('utf-8', 'replace')[-4000:])
        raise SystemExit(f'browser_test: error: exit code {done.returncode}: {" ".join(cmd)}')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--what', required=True, choices=['demo', 'campaign', 'docs_img'])
    ap.add_argument('--build', required=True)
    ap.add_argument('--source', required=True)
    ap.add_argument('--chromium', default=os.environ.get('CHROMIUM', '/usr/bin/chromium'))
    args = ap.parse_args()
    if not shutil.which(args.chromium):
        print(f'browser_test: {args.chromium} not found: skipped (./dev installs chromium)')
        return 77
    sdhcal = os.path.join(os.path.abspath(args.build), 'sdhcal')
    scratch = os.path.join(os.path.abspath(args.build), 'browser-tests', args.what)
    if args.what != 'docs_img':
        shutil.rmtree(scratch, ignore_errors=True)
        os.makedirs(scratch)
    if args.what == 'demo':
        target = os.path.join(scratch, 'demo-output')
        run([sdhcal, 'demo', '--output_dir=' + target, '--threads=2'])
    elif args.what == 'campaign':
        target = os.path.join(scratch, 'campaign')
        snakemake = shutil.which('snakemake')
        if not snakemake:
            print('browser_test: snakemake not found: skipped (./dev installs it)')
            return 77
        src = os.path.abspath(args.source)
        run([snakemake, '--cores', '2', '-q', '-s', os.path.join(src, 'workflow', 'Snakefile'),
             '--configfile', os.path.join(src, 'workflow', 'config_test.yaml'),
             '--directory', scratch, '--config', 'sdhcal=' + sdhcal, 'results=' + target])
    else:
        target = os.path.join(os.path.abspath(args.source), 'docs', 'img')
    check = [sys.executable, os.path.join(HERE, 'check_pages.py'), '--chromium=' + args.chromium,
             target]
    print('$ ' + ' '.join(check), flush=True)
    return subprocess.run(check).returncode


if __name__ == '__main__':
    sys.exit(main())
