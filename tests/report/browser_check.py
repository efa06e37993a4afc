#!/usr/bin/python3
"""Opens a pmloci report (index.html) in headless Chromium through the DevTools protocol and
checks it the way a reader sees it:

  - no console error, no uncaught exception, no failed load (Log, Runtime and Network events);
  - every <img> decoded (naturalWidth > 0) and every local link resolving to a file inside DIR;
  - the page text and the SVG figures show the Greek letters as Unicode (no font "Symbol");
  - the 3-D view renders: a screenshot of its canvas is not blank (pixel statistics), and
    turning every surface off changes it (the toggles work).

Standard library only (a minimal WebSocket client and PNG decoder). Exit status 0 when every
check passes, 1 with the failures listed otherwise, 77 when no browser is installed.

usage: browser_check.py CHROMIUM DIR/index.html
"""

import base64
import json
import os
import re
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request
import zlib

GREEK = ["θ", "ψ", "δ", "Δ"]


class WebSocket:
    """A client WebSocket (RFC 6455) for one DevTools target: text frames only."""

    def __init__(self, url):
        u = urllib.parse.urlparse(url)
        self.sock = socket.create_connection((u.hostname, u.port), timeout=60)
        key = base64.b64encode(os.urandom(16)).decode()
        request = (f"GET {u.path} HTTP/1.1\r\nHost: {u.hostname}:{u.port}\r\n"
                   "Upgrade: websocket\r\nConnection: Upgrade\r\n"
                   f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\n\r\n")
        self.sock.sendall(request.encode())
        response = b""
        while b"\r\n\r\n" not in response:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise RuntimeError("DevTools closed the connection during the handshake")
            response += chunk
        if b" 101 " not in response.split(b"\r\n", 1)[0]:
            raise RuntimeError("DevTools handshake failed: " + response.decode(errors="replace"))
        self.buffer = response.split(b"\r\n\r\n", 1)[1]

    def send(self, text):
        data = text.encode()
        header = bytes([0x81])
        n = len(data)
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 65536:
            header += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(data))
        self.sock.sendall(header + mask + masked)

    def _read(self, n):
        while len(self.buffer) < n:
            chunk = self.sock.recv(1 << 20)
            if not chunk:
                raise RuntimeError("DevTools closed the connection")
            self.buffer += chunk
        out, self.buffer = self.buffer[:n], self.buffer[n:]
        return out

    def receive(self):
        message = b""
        while True:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            payload = self._read(n)
            opcode = b0 & 0x0F
            if opcode == 0x8:
                raise RuntimeError("DevTools closed the connection")
            if opcode in (0x9, 0xA):  # ping/pong: ignore
                continue
            message += payload
            if b0 & 0x80:
                return message.decode()


class Page:
    """One page target: commands with their replies, events collected on the way."""

    def __init__(self, ws):
        self.ws = ws
        self.next_id = 0
        self.events = []

    def call(self, method, **params):
        self.next_id += 1
        self.ws.send(json.dumps({"id": self.next_id, "method": method, "params": params}))
        while True:
            m = json.loads(self.ws.receive())
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            if "method" in m:
                self.events.append(m)

    def wait_event(self, method, timeout):
        end = time.time() + timeout
        for e in self.events:
            if e["method"] == method:
                return e
        while time.time() < end:
            self.ws.sock.settimeout(max(0.1, end - time.time()))
            try:
                m = json.loads(self.ws.receive())
            except socket.timeout:
                break
            if "method" in m:
                self.events.append(m)
                if m["method"] == method:
                    return m
        return None

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True,
                      awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError("evaluate failed: " + json.dumps(r["exceptionDetails"]))
        return r["result"].get("value")


def decode_png(data):
    """(width, height, rows of RGB tuples) of an 8-bit, non-interlaced RGB or RGBA PNG."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        n = struct.unpack(">I", data[pos:pos + 4])[0]
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (2, 6) and interlace == 0, "unsupported PNG"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 0xFF
            elif f == 2:
                line[i] = (line[i] + b) & 0xFF
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 0xFF
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 0xFF
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def pixel_statistics(png):
    """(fraction of pixels differing from the most frequent colour, number of distinct colours)."""
    width, height, rows = decode_png(png)
    counts = {}
    for row in rows:
        for p in row:
            counts[p] = counts.get(p, 0) + 1
    background = max(counts.values())
    return 1.0 - background / (width * height), len(counts)


def canvas_shot(page):
    rect = page.evaluate(
        "(() => { const r = document.getElementById('view3d-canvas').getBoundingClientRect();"
        " return [r.x + window.scrollX, r.y + window.scrollY, r.width, r.height]; })()")
    shot = page.call("Page.captureScreenshot", format="png", captureBeyondViewport=True,
                     clip={"x": rect[0], "y": rect[1], "width": rect[2], "height": rect[3],
                           "scale": 1})
    return base64.b64decode(shot["data"])


def check(chromium, index):
    failures = []
    index = os.path.abspath(index)
    root = os.path.dirname(index)
    profile = tempfile.mkdtemp(prefix="pmloci-chromium-")
    args = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--use-gl=swiftshader",
            "--enable-unsafe-swiftshader", "--disable-quic", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            "--window-size=1280,1000", "--remote-debugging-port=0", "--remote-allow-origins=*",
            f"--user-data-dir={profile}", "about:blank"]
    browser = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        port = None
        end = time.time() + 60
        while time.time() < end and port is None:
            line = browser.stderr.readline()
            if not line:
                break
            m = re.search(r"DevTools listening on ws://[^:]+:(\d+)/", line)
            if m:
                port = int(m.group(1))
        if port is None:
            return ["Chromium did not start its DevTools endpoint"]
        targets = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list",
                                                   timeout=30))
        target = next(t for t in targets if t.get("type") == "page")
        page = Page(WebSocket(target["webSocketDebuggerUrl"]))
        for domain in ("Page", "Runtime", "Log", "Network"):
            page.call(domain + ".enable")
        page.call("Page.navigate", url="file://" + urllib.parse.quote(index))
        if page.wait_event("Page.loadEventFired", 60) is None:
            failures.append("the page did not finish loading within 60 s")
        # The viewer sets window.pmlociView.ready after its first frame.
        ready = False
        for _ in range(100):
            if page.evaluate("!!(window.pmlociView && window.pmlociView.ready)"):
                ready = True
                break
            time.sleep(0.2)
        if not ready:
            failures.append("the 3-D view never reported a rendered frame")

        images = page.evaluate(
            "Array.from(document.images).map(i => [i.getAttribute('src'), i.complete, "
            "i.naturalWidth])")
        for src, complete, width in images:
            if not complete or width == 0:
                failures.append(f"image not shown: {src}")
        links = page.evaluate(
            "Array.from(document.querySelectorAll('[href],[src]')).map(e => "
            "e.getAttribute('href') || e.getAttribute('src'))")
        for link in links:
            if link.startswith("#"):
                continue
            path = urllib.parse.unquote(link.split("#")[0])
            target_path = os.path.normpath(os.path.join(root, path))
            if "://" in link or os.path.isabs(path) or not target_path.startswith(root + os.sep) \
                    or not os.path.isfile(target_path):
                failures.append(f"unresolved link: {link}")

        text = page.evaluate("document.body.innerText")
        for letter in GREEK:
            if letter not in text:
                failures.append(f"the page text does not show {letter}")
        svgs = [i[0] for i in images if i[0] and i[0].endswith(".svg")]
        shown = set()
        for svg in svgs:
            with open(os.path.join(root, svg), encoding="utf-8") as f:
                content = f.read()
            if 'font-family="Symbol"' in content or "font-family:Symbol" in content:
                failures.append(f"{svg} uses the Symbol font for Greek letters")
            shown.update(letter for letter in GREEK if letter in content)
        for letter in GREEK:
            if svgs and letter not in shown:
                failures.append(f"no figure shows {letter} as Unicode text")

        if ready:
            fraction, colours = pixel_statistics(canvas_shot(page))
            print(f"3-D view: {100 * fraction:.1f} % of the pixels drawn, {colours} colours")
            if fraction < 0.02 or colours < 16:
                failures.append(f"the 3-D view is blank ({100 * fraction:.2f} % drawn, "
                                f"{colours} colours)")
            hidden = page.evaluate(
                "(() => { const boxes = document.querySelectorAll('#view3d-controls "
                "input[type=checkbox]'); boxes.forEach(b => { if (b.checked) b.click(); });"
                " return boxes.length; })()")
            time.sleep(0.5)
            off, _ = pixel_statistics(canvas_shot(page))
            print(f"3-D view with its {hidden} layers off: {100 * off:.1f} % drawn")
            if hidden < 3 or not off < 0.5 * fraction:
                failures.append(f"turning the {hidden} layers off did not clear the view "
                                f"({100 * fraction:.1f} % -> {100 * off:.1f} %)")

        # Events last: everything the page did is in by now.
        page.call("Runtime.evaluate", expression="1")
        for e in page.events:
            p = e.get("params", {})
            if e["method"] == "Runtime.exceptionThrown":
                failures.append("uncaught exception: " +
                                json.dumps(p.get("exceptionDetails", {}))[:400])
            elif e["method"] == "Runtime.consoleAPICalled" and p.get("type") in ("error",
                                                                                   "assert"):
                failures.append("console error: " + json.dumps(p.get("args", []))[:400])
            elif e["method"] == "Log.entryAdded" and p["entry"].get("level") == "error":
                failures.append("log error: " + p["entry"].get("text", "")[:400])
            elif e["method"] == "Network.loadingFailed":
                failures.append("failed load: " + json.dumps(p)[:400])
    finally:
        browser.kill()
        browser.wait()
        shutil.rmtree(profile, ignore_errors=True)
    return failures


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    chromium, index = sys.argv[1], sys.argv[2]
    if not (os.path.isfile(chromium) and os.access(chromium, os.X_OK)):
        print(f"SKIPPED: no browser at {chromium} (install Debian's chromium to run this check)")
        return 77
    failures = check(chromium, index)
    for f in failures:
        print("FAIL:", f)
    if not failures:
        print("index.html: no console error, every image and link resolves, Greek letters shown,"
              " 3-D view rendered")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
