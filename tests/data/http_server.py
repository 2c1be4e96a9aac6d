#!/usr/bin/env python3
"""A local HTTP server standing in for the dataset hosts in the tests (no machine here reaches
them). Serves the files under ROOT with Range requests (resume), HEAD, and misbehaviours a test
asks for in ROOT/.behaviour.json, per path:
  {"/a.tgz": {"drop_after": 5000,   # the first GET sends 5000 bytes, then drops the connection
              "fail_first": 2,      # the first 2 GETs answer 503
              "status": 404,        # every GET answers this status
              "no_range": true,     # Range is ignored (the whole file, 200)
              "rate": 1000000,      # bytes per second at most
              "trickle": 2,         # bytes per second, one byte at a time (a server that never quite stalls)
              "html": true,         # 200 with an HTML page (Content-Type text/html) instead of the file
              "changing": true}}    # every GET serves other bytes (the file with its last 64 bytes changed)
Every request is appended to ROOT/.requests.log as "METHOD PATH RANGE". Prints the port on the
first line of stdout once it listens (port 0: any free port)."""
import http.server
import json
import os
import sys
import threading
import time

ROOT = os.path.abspath(sys.argv[1])
PORT = int(sys.argv[2]) if len(sys.argv) > 2 else 0
lock = threading.Lock()
counts = {}


def behaviour(path):
    try:
        with open(os.path.join(ROOT, ".behaviour.json")) as f:
            return json.load(f).get(path, {})
    except (OSError, ValueError):
        return {}


class Handler(http.server.BaseHTTPRequestHandler):
    protocol_version = "HTTP/1.1"

    def log_message(self, *args):
        pass

    def record(self):
        with lock:
            with open(os.path.join(ROOT, ".requests.log"), "a") as f:
                f.write("%s %s %s\n" % (self.command, self.path, self.headers.get("Range", "-")))
            counts[self.path] = counts.get(self.path, 0) + 1
            return counts[self.path]

    def target(self):
        rel = self.path.split("?")[0].lstrip("/")
        p = os.path.normpath(os.path.join(ROOT, rel))
        if not p.startswith(ROOT + os.sep) or os.path.basename(p).startswith(".") or not os.path.isfile(p):
            return None
        return p

    def answer(self, status, body=b""):
        self.send_response(status)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def do_HEAD(self):
        self.record()
        p = self.target()
        if p is None:
            return self.answer(404)
        self.send_response(200)
        self.send_header("Content-Length", str(os.path.getsize(p)))
        self.send_header("Accept-Ranges", "bytes")
        self.end_headers()

    def do_GET(self):
        n = self.record()
        b = behaviour(self.path)
        if "status" in b:
            return self.answer(int(b["status"]), b"error page\n")
        if n <= int(b.get("fail_first", 0)):
            return self.answer(503, b"busy\n")
        if b.get("html"):
            body = b"<!DOCTYPE html><html><body><h1>Please log in</h1></body></html>\n"
            self.send_response(200)
            self.send_header("Content-Type", "text/html; charset=utf-8")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)
            return
        p = self.target()
        if p is None:
            return self.answer(404, b"not found\n")
        size = os.path.getsize(p)
        start = 0
        rng = self.headers.get("Range")
        if rng and not b.get("no_range") and rng.startswith("bytes="):
            start = int(rng[6:].split("-")[0])
            if start >= size:
                self.send_response(416)
                self.send_header("Content-Range", "bytes */%d" % size)
                self.send_header("Content-Length", "0")
                self.end_headers()
                return
            self.send_response(206)
            self.send_header("Content-Range", "bytes %d-%d/%d" % (start, size - 1, size))
        else:
            self.send_response(200)
        self.send_header("Content-Length", str(size - start))
        self.send_header("Accept-Ranges", "bytes")
        self.end_headers()
        drop = int(b.get("drop_after", -1)) if n == 1 else -1
        rate = float(b.get("rate", 0))
        trickle = float(b.get("trickle", 0))
        data = open(p, "rb").read()
        if b.get("changing"):  # other bytes every time, the same length
            tail = bytes((x + n) % 256 for x in data[-64:])
            data = data[:-64] + tail
        import io
        with io.BytesIO(data) as f:
            f.seek(start)
            sent = 0
            while True:
                chunk = f.read(1 if trickle > 0 else 4096)
                if trickle > 0:
                    time.sleep(1.0 / trickle)
                if not chunk:
                    break
                if drop >= 0 and sent + len(chunk) > drop:
                    self.wfile.write(chunk[: drop - sent])
                    self.wfile.flush()
                    self.close_connection = True
                    self.connection.shutdown(2)
                    return
                self.wfile.write(chunk)
                sent += len(chunk)
                if rate > 0:
                    time.sleep(len(chunk) / rate)


class Server(http.server.ThreadingHTTPServer):
    def handle_error(self, request, client_address):
        if not isinstance(sys.exc_info()[1], (ConnectionError, BrokenPipeError)):
            super().handle_error(request, client_address)


server = Server(("127.0.0.1", PORT), Handler)
print(server.server_address[1], flush=True)
server.serve_forever()
