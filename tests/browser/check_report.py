#!/usr/bin/python3
"""Opens a bench HTML report in Debian's headless Chromium and checks it as a user would see it.

Drives the browser over the DevTools protocol on a pipe (--remote-debugging-pipe: requests on
fd 3, replies on fd 4, NUL-terminated JSON), with nothing but the standard library. Checks:
no JavaScript error or console error, no request leaves the page's own file (the report is
self-contained), the tables are there, a click on a column heading sorts the rows (a real mouse
event at the heading's position), a click on a run opens its detail with its plots; measures
the load time and saves a screenshot. Prints one JSON object; exit 0 when every check passed.

  check_report.py REPORT.html OUT_DIR [--chromium PATH] [--timeout S]
"""
import argparse
import base64
import json
import os
import pathlib
import select
import shutil
import subprocess
import sys
import tempfile
import time


class Browser:
    def __init__(self, chromium, timeout):
        self.timeout = timeout
        self.profile = tempfile.mkdtemp(prefix="bench-chromium-")
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        args = [chromium, "--headless=new", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
                "--disable-extensions", "--disable-background-networking", "--disable-sync", "--mute-audio",
                "--hide-scrollbars", "--remote-debugging-pipe", "--user-data-dir=" + self.profile,
                "--window-size=1280,900", "about:blank"]
        if os.geteuid() == 0:
            args.insert(1, "--no-sandbox")  # Chromium refuses to run as root with its sandbox
        # The pipe ends must be fds 3 and 4 in the child.
        def child_fds():
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)
        self.proc = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=child_fds, stdout=subprocess.DEVNULL,
                                     stderr=subprocess.PIPE)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buf = b""
        self.next_id = 0
        self.events = []

    def close(self):
        try:
            self.send("Browser.close", wait=False)
        except Exception:
            pass
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        shutil.rmtree(self.profile, ignore_errors=True)

    def _read_message(self, deadline):
        while b"\0" not in self.buf:
            left = deadline - time.time()
            if left <= 0:
                raise TimeoutError("no answer from Chromium within %.0f s" % self.timeout)
            ready, _, _ = select.select([self.from_browser], [], [], left)
            if not ready:
                continue
            chunk = os.read(self.from_browser, 1 << 20)
            if not chunk:
                err = self.proc.stderr.read().decode(errors="replace") if self.proc.poll() is not None else ""
                raise RuntimeError("Chromium closed the pipe " + err[-2000:])
            self.buf += chunk
        msg, self.buf = self.buf.split(b"\0", 1)
        return json.loads(msg)

    def send(self, method, params=None, session=None, wait=True):
        self.next_id += 1
        msg = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self.to_browser, json.dumps(msg).encode() + b"\0")
        if not wait:
            return None
        deadline = time.time() + self.timeout
        while True:
            m = self._read_message(deadline)
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError("%s: %s" % (method, m["error"]))
                return m.get("result", {})
            self.events.append(m)

    def wait_event(self, method, deadline):
        while True:
            for i, e in enumerate(self.events):
                if e.get("method") == method:
                    return self.events.pop(i)
            self.events.append(self._read_message(deadline))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("html")
    ap.add_argument("out")
    ap.add_argument("--chromium", default=shutil.which("chromium") or "/usr/bin/chromium")
    ap.add_argument("--timeout", type=float, default=60)
    a = ap.parse_args()
    page = pathlib.Path(a.html).resolve()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    result = {"page": str(page), "errors": [], "checks": {}}
    failures = []

    b = Browser(a.chromium, a.timeout)
    try:
        target = next(t for t in b.send("Target.getTargets")["targetInfos"] if t["type"] == "page")
        s = b.send("Target.attachToTarget", {"targetId": target["targetId"], "flatten": True})["sessionId"]
        for domain in ("Runtime", "Log", "Page", "Network"):
            b.send(domain + ".enable", session=s)
        b.send("Emulation.setDeviceMetricsOverride", {"width": 1280, "height": 900, "deviceScaleFactor": 1, "mobile": False}, session=s)
        t0 = time.time()
        b.send("Page.navigate", {"url": page.as_uri()}, session=s)
        b.wait_event("Page.loadEventFired", time.time() + a.timeout)
        result["load_wall_ms"] = round((time.time() - t0) * 1000, 1)

        def js(expr):
            r = b.send("Runtime.evaluate", {"expression": expr, "returnByValue": True, "awaitPromise": True}, session=s)
            if "exceptionDetails" in r:
                raise RuntimeError("page script check failed: %s" % r["exceptionDetails"].get("text"))
            return r["result"].get("value")

        result["timing_ms"] = js("""(() => { const n = performance.getEntriesByType('navigation')[0];
            return {dom_content_loaded: n.domContentLoadedEventEnd, load: n.loadEventEnd}; })()""")
        result["checks"]["ready"] = js("document.body.getAttribute('data-ready') === '1'")
        result["checks"]["paper_tables"] = js("document.querySelectorAll('table.paper').length")
        result["checks"]["overview_rows"] = js("document.querySelectorAll('#overview-table tbody tr').length")
        result["checks"]["run_rows"] = js("document.querySelectorAll('#runs-table tbody tr').length")
        result["checks"]["failed_cells_with_reason"] = js(
            "Array.from(document.querySelectorAll('td.failed')).filter(td => (td.title || '').length > 0).length")
        result["checks"]["failed_cells"] = js("document.querySelectorAll('td.failed').length")
        result["checks"]["diverged_cells_with_reason"] = js(
            "Array.from(document.querySelectorAll('td.diverged')).filter(td => (td.title || '').length > 0).length")
        result["checks"]["trajectory_plots"] = js("document.querySelectorAll('#trajectories svg polyline').length")
        result["failed_reasons"] = js("Array.from(document.querySelectorAll('td.failed')).map(td => td.title).slice(0, 5)")

        def click(selector):
            box = js("""(() => { const e = document.querySelector(%s); if (!e) return null; e.scrollIntoView({block: 'center'});
                const r = e.getBoundingClientRect(); return {x: r.left + r.width / 2, y: r.top + r.height / 2}; })()""" % json.dumps(selector))
            if box is None:
                raise RuntimeError("nothing to click at " + selector)
            for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
                b.send("Input.dispatchMouseEvent", {"type": kind, "x": box["x"], "y": box["y"], "button": "left", "clickCount": 1}, session=s)

        # Sorting: the runs table by its ATE column (5th), ascending then descending.
        col_values = "Array.from(document.querySelectorAll('#runs-table tbody tr')).map(r => r.cells[4].getAttribute('data-v'))"
        before = js(col_values)
        click("#runs-table thead th:nth-child(5)")
        asc = js(col_values)
        click("#runs-table thead th:nth-child(5)")
        desc = js(col_values)
        nums = lambda v: [float(x) for x in v if x is not None]
        result["checks"]["sort_ascending"] = nums(asc) == sorted(nums(asc)) and asc[:len(nums(asc))] == [x for x in asc if x is not None]
        result["checks"]["sort_descending"] = nums(desc) == sorted(nums(desc), reverse=True)
        result["checks"]["sort_reordered"] = asc != before or desc != before
        result["checks"]["aria_sort"] = js("document.querySelector('#runs-table thead th:nth-child(5)').getAttribute('aria-sort')")

        # A run's detail: the first successful run with a trajectory.
        idx = js("(() => { const d = JSON.parse(document.getElementById('bench-data').textContent);"
                 " return d.runs.findIndex(r => r.top); })()")
        if idx is not None and idx >= 0:
            click('tr.run[data-run="%d"]' % idx)
            result["checks"]["detail_open"] = js("!document.getElementById('run-detail').hidden")
            result["checks"]["detail_plots"] = js("document.querySelectorAll('#run-detail svg').length")
            result["checks"]["detail_links"] = js("document.querySelectorAll('#run-detail a[href]').length")
            js("document.getElementById('run-detail').scrollIntoView({block: 'start'})")
            detail = b.send("Page.captureScreenshot", {"format": "png"}, session=s)
            (out / "report-detail.png").write_bytes(base64.b64decode(detail["data"]))
        js("window.scrollTo(0, 0)")
        shot = b.send("Page.captureScreenshot", {"format": "png"}, session=s)
        png = out / "report.png"
        png.write_bytes(base64.b64decode(shot["data"]))
        result["screenshot"] = str(png)

        # Everything the page said or asked for while it was open.
        for e in b.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                result["errors"].append("exception: %s %s" % (d.get("text"), d.get("exception", {}).get("description", "")))
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                result["errors"].append("console.%s: %s" % (p["type"], " ".join(str(x.get("value", x.get("description"))) for x in p.get("args", []))))
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                result["errors"].append("log: %s %s" % (p["entry"].get("text"), p["entry"].get("url", "")))
            elif m == "Network.requestWillBeSent":
                url = p.get("request", {}).get("url", "")
                if url != page.as_uri() and not url.startswith("data:") and not url.startswith("about:"):
                    result["errors"].append("request outside the page: " + url)
    except Exception as e:  # the report of a failed check is the result
        failures.append("driver: %s" % e)
    finally:
        b.close()

    c = result["checks"]
    if result["errors"]:
        failures.append("%d error(s) in the page" % len(result["errors"]))
    for key in ("ready", "sort_ascending", "sort_descending", "sort_reordered", "detail_open"):
        if c.get(key) is not True:
            failures.append("check %s: %r" % (key, c.get(key)))
    if c.get("aria_sort") != "descending":
        failures.append("check aria_sort: %r" % c.get("aria_sort"))
    for key in ("paper_tables", "overview_rows", "run_rows", "detail_plots"):
        if not c.get(key):
            failures.append("check %s: %r" % (key, c.get(key)))
    if c.get("failed_cells_with_reason") != c.get("failed_cells"):
        failures.append("a FAILED cell without its reason")
    result["failures"] = failures
    print(json.dumps(result, indent=2))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
