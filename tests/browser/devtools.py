"""Debian's headless Chromium driven over the DevTools protocol on a pipe, with nothing but the
standard library: the part every page check of tests/browser shares (check_report.py for
index.html, check_history.py for history.html).

--remote-debugging-pipe: requests on fd 3, replies on fd 4, NUL-terminated JSON.
"""
import argparse
import base64
import json
import os
import pathlib
import select
import shutil
import subprocess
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


class Page:
    """One page open in its own tab: evaluate JavaScript, click like a mouse, take screenshots,
    and say afterwards what went wrong while it was open (exceptions, console errors, requests
    leaving the page's own file)."""

    def __init__(self, browser, path, timeout):
        self.b, self.path, self.timeout = browser, path, timeout
        target = next(t for t in browser.send("Target.getTargets")["targetInfos"] if t["type"] == "page")
        self.s = browser.send("Target.attachToTarget", {"targetId": target["targetId"], "flatten": True})["sessionId"]
        for domain in ("Runtime", "Log", "Page", "Network"):
            browser.send(domain + ".enable", session=self.s)
        browser.send("Emulation.setDeviceMetricsOverride", {"width": 1280, "height": 900, "deviceScaleFactor": 1, "mobile": False},
                     session=self.s)
        t0 = time.time()
        browser.send("Page.navigate", {"url": path.as_uri()}, session=self.s)
        browser.wait_event("Page.loadEventFired", time.time() + timeout)
        self.load_wall_ms = round((time.time() - t0) * 1000, 1)

    def js(self, expr):
        r = self.b.send("Runtime.evaluate", {"expression": expr, "returnByValue": True, "awaitPromise": True}, session=self.s)
        if "exceptionDetails" in r:
            raise RuntimeError("page script check failed: %s" % r["exceptionDetails"].get("text"))
        return r["result"].get("value")

    def click(self, selector):
        box = self.js("""(() => { const e = document.querySelector(%s); if (!e) return null; e.scrollIntoView({block: 'center'});
            const r = e.getBoundingClientRect(); return {x: r.left + r.width / 2, y: r.top + r.height / 2}; })()""" % json.dumps(selector))
        if box is None:
            raise RuntimeError("nothing to click at " + selector)
        for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
            self.b.send("Input.dispatchMouseEvent", {"type": kind, "x": box["x"], "y": box["y"], "button": "left", "clickCount": 1}, session=self.s)

    def screenshot(self, png):
        shot = self.b.send("Page.captureScreenshot", {"format": "png"}, session=self.s)
        png.write_bytes(base64.b64decode(shot["data"]))
        return str(png)

    def errors(self):
        out = []
        for e in self.b.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                d = p.get("exceptionDetails", {})
                out.append("exception: %s %s" % (d.get("text"), d.get("exception", {}).get("description", "")))
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console.%s: %s" % (p["type"], " ".join(str(x.get("value", x.get("description"))) for x in p.get("args", []))))
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                out.append("log: %s %s" % (p["entry"].get("text"), p["entry"].get("url", "")))
            elif m == "Network.requestWillBeSent":
                url = p.get("request", {}).get("url", "")
                if url != self.path.as_uri() and not url.startswith("data:") and not url.startswith("about:"):
                    out.append("request outside the page: " + url)
        return out


def default_chromium():
    return shutil.which("chromium") or "/usr/bin/chromium"


def check_page(inspect, judge):
    """The command line every page check shares: PAGE.html OUT_DIR [--chromium PATH] [--timeout S].
    Opens the page, calls inspect(page, out_dir, checks) to fill the dict of what it saw, collects
    what went wrong in the page, and judge(checks) -> the failed checks; prints one JSON object and
    returns the exit code (0 when every check passed)."""
    ap = argparse.ArgumentParser()
    ap.add_argument("html")
    ap.add_argument("out")
    ap.add_argument("--chromium", default=default_chromium())
    ap.add_argument("--timeout", type=float, default=60)
    a = ap.parse_args()
    page = pathlib.Path(a.html).resolve()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    result = {"page": str(page), "errors": [], "checks": {}}
    failures = []
    b = Browser(a.chromium, a.timeout)
    try:
        pg = Page(b, page, a.timeout)
        result["load_wall_ms"] = pg.load_wall_ms
        inspect(pg, out, result)
        result["errors"] = pg.errors()
    except Exception as e:  # the report of a failed check is the result
        failures.append("driver: %s" % e)
    finally:
        b.close()
    if result["errors"]:
        failures.append("%d error(s) in the page" % len(result["errors"]))
    failures += judge(result["checks"])
    result["failures"] = failures
    print(json.dumps(result, indent=2))
    return 1 if failures else 0
