#!/usr/bin/env python3
"""Loads a self-contained HTML page in headless Chromium and checks it.

Usage:
  check_page.py PAGE.html [--expect KEY=VALUE ...] [--screenshot OUT.png]
                [--size 1280x800] [--budget-ms 5000]

What it checks (exit status 0 only when all hold):
  * the page loads offline: every host name resolves to nothing, so a page
    that fetches a script, font or stylesheet from the network fails;
  * no console errors: a prelude injected before the page's own scripts
    records console.error calls, uncaught exceptions, unhandled promise
    rejections and failed resource loads;
  * the page's own report: a page under test writes, once it has rendered,
        <pre id="sinew-check">{"series": 12, "frames": 251, ...}</pre>
    (JSON; hidden or not) and every --expect KEY=VALUE must match a field
    (numbers compared numerically, everything else as JSON text).
  * --screenshot writes a PNG of the rendered page (kept in docs/).

The page is never modified on disk: a copy with the prelude is loaded from a
temporary directory next to the original (so relative paths still resolve).
"""
import argparse
import html
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

PRELUDE = r"""<script>(function(){
  var errs = [];
  function put(){
    var el = document.getElementById('sinew-errors');
    if (!el) { el = document.createElement('pre'); el.id = 'sinew-errors';
      el.style.display = 'none'; document.documentElement.appendChild(el); }
    el.textContent = JSON.stringify(errs);
  }
  function add(kind, msg){ errs.push(kind + ': ' + String(msg)); put(); }
  var ce = console.error;
  console.error = function(){ add('console.error',
      Array.prototype.map.call(arguments, String).join(' ')); ce.apply(console, arguments); };
  window.addEventListener('error', function(e){
    if (e.target && e.target !== window && (e.target.src || e.target.href))
      add('resource', e.target.src || e.target.href);
    else add('uncaught', e.message + ' at ' + e.filename + ':' + e.lineno);
  }, true);
  window.addEventListener('unhandledrejection', function(e){ add('unhandledrejection', e.reason); });
  put();
})();</script>"""


def find_chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    sys.exit("check_page: error: no chromium in PATH (scripts/install-deps.sh installs "
             "Debian's 'chromium')")


def with_prelude(text):
    m = re.search(r"<head[^>]*>", text, re.IGNORECASE)
    if m:
        return text[:m.end()] + PRELUDE + text[m.end():]
    m = re.search(r"<html[^>]*>", text, re.IGNORECASE)
    if m:
        return text[:m.end()] + PRELUDE + text[m.end():]
    return PRELUDE + text


def run_chromium(chromium, url, extra, budget_ms, profile):
    cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu",
           "--disable-dev-shm-usage", "--no-first-run", "--user-data-dir=" + profile,
           "--host-resolver-rules=MAP * ~NOTFOUND",
           "--virtual-time-budget=%d" % budget_ms] + extra + [url]
    try:
        return subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        sys.exit("check_page: error: chromium did not finish within 120 s on " + url)


def element_text(dom, elem_id):
    m = re.search(r'<pre[^>]*id="%s"[^>]*>(.*?)</pre>' % re.escape(elem_id), dom, re.S)
    return html.unescape(m.group(1)) if m else None


def matches(actual, wanted):
    try:
        return float(actual) == float(wanted)
    except (TypeError, ValueError):
        pass
    try:
        return actual == json.loads(wanted)
    except ValueError:
        return str(actual) == wanted


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("page")
    ap.add_argument("--expect", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--screenshot", metavar="OUT.png")
    ap.add_argument("--size", default="1280x800")
    ap.add_argument("--budget-ms", type=int, default=5000)
    args = ap.parse_args()

    page = os.path.abspath(args.page)
    if not os.path.isfile(page):
        sys.exit("check_page: error: %s: no such file" % page)
    with open(page, encoding="utf-8") as f:
        text = f.read()
    chromium = find_chromium()
    failures = []
    tmp = tempfile.mkdtemp(prefix=".sinew-check-", dir=os.path.dirname(page))
    try:
        probe = os.path.join(tmp, os.path.basename(page))
        # Relative references resolve against the original directory.
        base = '<base href="file://%s/">' % os.path.dirname(page)
        with open(probe, "w", encoding="utf-8") as f:
            f.write(with_prelude(text).replace(PRELUDE, PRELUDE + base, 1))
        res = run_chromium(chromium, "file://" + probe, ["--dump-dom"], args.budget_ms,
                           os.path.join(tmp, "profile"))
        dom = res.stdout
        if res.returncode != 0 or "<html" not in dom.lower():
            failures.append("chromium failed (exit %d): %s" % (res.returncode, res.stderr[-2000:]))
        errs = element_text(dom, "sinew-errors")
        if errs is None:
            failures.append("the error-recording prelude did not run (page did not load?)")
        else:
            for e in json.loads(errs):
                failures.append("page error: " + e)
        report_text = element_text(dom, "sinew-check")
        report = None
        if report_text is None:
            if args.expect:
                failures.append('the page wrote no <pre id="sinew-check"> report')
        else:
            try:
                report = json.loads(report_text)
            except ValueError as e:
                failures.append("sinew-check is not JSON (%s): %r" % (e, report_text[:200]))
        if report is not None:
            print("check_page: report: " + json.dumps(report, sort_keys=True))
            for exp in args.expect:
                key, sep, wanted = exp.partition("=")
                if not sep:
                    sys.exit("check_page: error: --expect wants KEY=VALUE, got " + exp)
                if key not in report:
                    failures.append("report has no field '%s'" % key)
                elif not matches(report[key], wanted):
                    failures.append("%s = %s, expected %s" % (key, json.dumps(report[key]), wanted))
        if args.screenshot:
            w, _, h = args.size.partition("x")
            out = os.path.abspath(args.screenshot)
            shot = run_chromium(chromium, "file://" + probe,
                                ["--hide-scrollbars", "--window-size=%s,%s" % (w, h),
                                 "--screenshot=" + out], args.budget_ms,
                                os.path.join(tmp, "profile2"))
            if shot.returncode != 0 or not os.path.isfile(out) or os.path.getsize(out) == 0:
                failures.append("screenshot failed: " + shot.stderr[-1000:])
            else:
                print("check_page: screenshot %s (%d bytes)" % (out, os.path.getsize(out)))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("check_page: FAIL: " + f, file=sys.stderr)
    if failures:
        return 1
    print("check_page: OK: %s loads offline without console errors" % page)
    return 0


if __name__ == "__main__":
    sys.exit(main())
