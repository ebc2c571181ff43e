"""A live view of SMACH state machines in a browser, for where smach_viewer is not installed.

The state is what smach's introspection topics say (container structure and status, as
smach_ros publishes them for any executive); the ROS node (ros/smach_view.py) feeds it and
this module draws it: a Graphviz layout of each container, the active states highlighted,
the userdata in short form. Userdata comes pickled over the network, so it is read with an
unpickler that builds plain values only (dicts, lists, strings, numbers) and refuses any
class or function: what a hostile node publishes is shown, never run.
"""
from __future__ import annotations

import base64
import binascii
import html
import io
import json
import pickle
import shutil
import subprocess
import threading
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Optional
from urllib.parse import parse_qs, urlparse

MAX_USERDATA_BYTES = 1 << 20   # a status message's pickled userdata decoded at most
MAX_KEYS = 40                  # userdata keys shown
MAX_VALUE_CHARS = 120          # of each value's text
DOT_TIMEOUT = 10.0


class _PlainUnpickler(pickle.Unpickler):
    def find_class(self, module, name):
        raise pickle.UnpicklingError(f"{module}.{name} is not a plain value")


def plain_userdata(local_data: str) -> dict:
    """The userdata of a status message (base64 of a pickled dict, as smach_ros sends it) as
    short texts by key; what is not plain data is said to be so, not loaded."""
    if not local_data:
        return {}
    if len(local_data) > MAX_USERDATA_BYTES * 4 // 3 + 4:
        return {"(userdata)": f"not shown: {len(local_data)} characters"}
    try:
        data = _PlainUnpickler(io.BytesIO(base64.b64decode(local_data, validate=True))).load()
    except (pickle.UnpicklingError, binascii.Error, EOFError, ValueError, TypeError, MemoryError,
            AttributeError, IndexError, KeyError, RecursionError) as exc:
        return {"(userdata)": f"not shown: {str(exc)[:MAX_VALUE_CHARS]}"}
    if not isinstance(data, dict):
        return {"(userdata)": f"not shown: a {type(data).__name__}, not a mapping"}
    out = {}
    for key in list(data)[:MAX_KEYS]:
        name = key[:MAX_VALUE_CHARS] if isinstance(key, str) else short(key, MAX_VALUE_CHARS)
        out[name] = short(data[key], MAX_VALUE_CHARS)
    if len(data) > MAX_KEYS:
        out["…"] = f"{len(data) - MAX_KEYS} more keys"
    return out


def short(value, budget: int) -> str:
    """A value as at most ``budget`` characters of JSON-like text, built piece by piece so that
    a small pickle of shared or cyclic references cannot make it large or slow."""
    parts: list = []
    _write(value, parts, [budget + 1], 0, set())
    text = "".join(parts)
    return text if len(text) <= budget else text[:budget - 1] + "…"


def _write(value, parts: list, left: list, depth: int, seen: set) -> None:
    def put(text: str):
        text = text[:left[0]]
        parts.append(text)
        left[0] -= len(text)
    if left[0] <= 0:
        return
    if isinstance(value, str):
        put(json.dumps(value[:left[0]], ensure_ascii=False))
    elif isinstance(value, bool) or value is None:
        put(json.dumps(value))
    elif isinstance(value, int):
        put(str(value) if value.bit_length() < 200 else f"<{value.bit_length()}-bit integer>")
    elif isinstance(value, float):
        put(repr(value))
    elif isinstance(value, (list, tuple, set, frozenset, dict)):
        if id(value) in seen or depth >= 6:
            put("…")
            return
        seen.add(id(value))
        pairs = value.items() if isinstance(value, dict) else ((None, v) for v in value)
        put("{" if isinstance(value, dict) else "[")
        for i, (k, v) in enumerate(pairs):
            if left[0] <= 0:
                break
            if i:
                put(", ")
            if isinstance(value, dict):
                _write(k, parts, left, depth + 1, seen)
                put(": ")
            _write(v, parts, left, depth + 1, seen)
        put("}" if isinstance(value, dict) else "]")
        seen.discard(id(value))
    else:
        put(f"<{type(value).__name__}>")


@dataclass
class Container:
    """One container of an introspection server: its structure and its latest status."""
    path: str
    children: list = field(default_factory=list)
    edges: list = field(default_factory=list)  # (outcome, from, to)
    outcomes: list = field(default_factory=list)
    active: list = field(default_factory=list)
    userdata: dict = field(default_factory=dict)
    version: int = 0

    def to_dot(self) -> str:
        """The container as a Graphviz graph: states as boxes (SVG ids ``state<index>``), the
        container's own outcomes as ovals, one arrow per transition labelled with its outcome."""
        ids = {name: f"state{i}" for i, name in enumerate(self.children)}
        ends = {name: f"outcome{i}" for i, name in enumerate(self.outcomes)}
        lines = ["digraph smach {", '  rankdir=TB; bgcolor="transparent";',
                 '  node [fontname="DejaVu Sans", fontsize=11]; edge [fontname="DejaVu Sans", fontsize=9];']
        for name, ident in ids.items():
            lines.append(f'  {_q(name)} [id={_q(ident)}, shape=box, style="rounded,filled", fillcolor="#e8eef7"];')
        for name, ident in ends.items():
            if name not in ids:
                lines.append(f'  {_q("outcome:" + name)} [id={_q(ident)}, label={_q(name)}, shape=ellipse, '
                             'style=filled, fillcolor="#f0f0f0"];')
        for outcome, src, dst in self.edges:
            target = dst if dst in ids else "outcome:" + dst
            if dst not in ids and dst not in ends:
                continue
            lines.append(f"  {_q(src)} -> {_q(target)} [label={_q(outcome)}];")
        lines.append("}")
        return "\n".join(lines)

    def summary(self) -> dict:
        ids = {name: f"state{i}" for i, name in enumerate(self.children)}
        return {"path": self.path, "active": self.active, "active_ids": [ids[a] for a in self.active if a in ids],
                "userdata": self.userdata, "version": self.version}


def _q(text: str) -> str:
    return '"' + str(text).replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ") + '"'


def layout_svg(dot: str) -> str:
    """The SVG Graphviz draws for ``dot``; a page saying what to install where it is missing."""
    exe = shutil.which("dot")
    if exe is None:
        return ('<svg xmlns="http://www.w3.org/2000/svg" width="480" height="40"><text x="4" y="24">'
                "Graphviz is not installed: apt-get install graphviz</text></svg>")
    try:
        done = subprocess.run([exe, "-Tsvg"], input=dot, capture_output=True, text=True, timeout=DOT_TIMEOUT)
    except subprocess.TimeoutExpired:
        return ('<svg xmlns="http://www.w3.org/2000/svg" width="480" height="40"><text x="4" y="24">'
                f"Graphviz took more than {DOT_TIMEOUT:g} s</text></svg>")
    if done.returncode != 0:
        return ('<svg xmlns="http://www.w3.org/2000/svg" width="480" height="40"><text x="4" y="24">'
                f"{html.escape(done.stderr.strip()[:200])}</text></svg>")
    svg = done.stdout
    return svg[svg.index("<svg"):] if "<svg" in svg else svg


class StateView:
    """What the page shows, updated from the introspection callbacks (any thread)."""

    def __init__(self):
        self._lock = threading.Lock()
        self._containers: dict[str, Container] = {}
        self._svg: dict[str, tuple[int, str]] = {}
        self._layout = threading.Lock()  # one Graphviz at a time, however often the page asks

    def on_structure(self, server: str, path: str, children, outcomes_from, outcomes_to, internal_outcomes,
                     container_outcomes):
        key = f"{server}:{path}"
        edges = list(zip(internal_outcomes, outcomes_from, outcomes_to))
        with self._lock:
            c = self._containers.setdefault(key, Container(path=key))
            if (list(children), edges, list(container_outcomes)) != (c.children, c.edges, c.outcomes):
                c.children, c.edges, c.outcomes = list(children), edges, list(container_outcomes)
                c.version += 1

    def on_status(self, server: str, path: str, active_states, local_data: str):
        key = f"{server}:{path}"
        with self._lock:
            c = self._containers.setdefault(key, Container(path=key))
            c.active = list(active_states)
        try:
            userdata = plain_userdata(local_data)
        except Exception as exc:  # noqa: BLE001 - what a status holds must not stop the view
            userdata = {"(userdata)": f"not shown: {type(exc).__name__}"}
        with self._lock:
            c.userdata = userdata

    def status(self) -> dict:
        with self._lock:
            return {"containers": [c.summary() for _, c in sorted(self._containers.items())]}

    def svg(self, key: str) -> Optional[str]:
        with self._lock:
            c = self._containers.get(key)
            if c is None:
                return None
            version, dot = c.version, c.to_dot()
            cached = self._svg.get(key)
        if cached and cached[0] == version:
            return cached[1]
        with self._layout:
            with self._lock:
                cached = self._svg.get(key)
            if cached and cached[0] == version:
                return cached[1]
            svg = layout_svg(dot)
            with self._lock:
                self._svg[key] = (version, svg)
        return svg


PAGE = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>SMACH live view</title>
<style>
body { font-family: "DejaVu Sans", sans-serif; margin: 1em; color: #222; }
h2 { font-size: 1.05em; margin: 0.6em 0 0.2em; }
.container { display: flex; gap: 2em; align-items: flex-start; margin-bottom: 1.5em; }
.graph svg { max-width: 62vw; height: auto; }
g.node.active path, g.node.active polygon, g.node.active ellipse { fill: #ffcc33; stroke: #b36b00; stroke-width: 2; }
table { border-collapse: collapse; font-size: 0.85em; }
td { border-bottom: 1px solid #ddd; padding: 2px 6px; vertical-align: top; font-family: monospace; }
#none { color: #888; }
</style></head>
<body>
<h1 style="font-size:1.2em">SMACH live view</h1>
<div id="none">Waiting for introspection topics (…/smach/container_structure)…</div>
<div id="containers"></div>
<script>
const versions = {};
function cell(text) { const td = document.createElement("td"); td.textContent = text; return td; }
async function refresh() {
  let status;
  try { status = await (await fetch("status.json", {cache: "no-store"})).json(); } catch (e) { return; }
  document.getElementById("none").style.display = status.containers.length ? "none" : "block";
  const root = document.getElementById("containers");
  for (const c of status.containers) {
    let box = document.getElementById("c:" + c.path);
    if (!box) {
      box = document.createElement("div"); box.id = "c:" + c.path;
      box.innerHTML = '<h2></h2><div class="container"><div class="graph"></div>' +
                      '<div><b>active:</b> <span class="active-names"></span><table></table></div></div>';
      box.querySelector("h2").textContent = c.path;
      root.appendChild(box);
    }
    if (versions[c.path] !== c.version) {
      const svg = await (await fetch("graph.svg?c=" + encodeURIComponent(c.path) + "&v=" + c.version)).text();
      box.querySelector(".graph").innerHTML = svg;
      versions[c.path] = c.version;
    }
    for (const g of box.querySelectorAll("g.node")) {
      g.classList.toggle("active", c.active_ids.includes(g.id));
    }
    box.querySelector(".active-names").textContent = c.active.join(", ") || "(none)";
    const table = box.querySelector("table");
    table.replaceChildren();
    for (const [k, v] of Object.entries(c.userdata)) {
      const tr = document.createElement("tr"); tr.append(cell(k), cell(v)); table.appendChild(tr);
    }
  }
}
refresh(); setInterval(refresh, 300);
</script>
</body></html>
"""


def serve(view: StateView, host: str = "127.0.0.1", port: int = 8765) -> ThreadingHTTPServer:
    """Serves the page (``/``), ``status.json`` and ``graph.svg?c=KEY`` in a daemon thread."""

    class Handler(BaseHTTPRequestHandler):
        def do_GET(self):  # noqa: N802 - http.server's name
            url = urlparse(self.path)
            if url.path in ("/", "/index.html"):
                self._send(200, "text/html; charset=utf-8", PAGE)
            elif url.path == "/status.json":
                self._send(200, "application/json", json.dumps(view.status()))
            elif url.path == "/graph.svg":
                key = parse_qs(url.query).get("c", [""])[0]
                svg = view.svg(key)
                self._send(200 if svg else 404, "image/svg+xml", svg or "<svg xmlns='http://www.w3.org/2000/svg'/>")
            else:
                self._send(404, "text/plain", "not found")

        def _send(self, code, kind, text):
            body = text.encode("utf-8")
            self.send_response(code)
            self.send_header("Content-Type", kind)
            self.send_header("Content-Length", str(len(body)))
            self.send_header("Cache-Control", "no-store")
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args):  # the node's log, not stderr per request
            pass

    Handler.timeout = 10  # seconds a client may take: a slow one does not hold a thread for ever
    server = ThreadingHTTPServer((host, port), Handler)
    server.daemon_threads = True
    threading.Thread(target=server.serve_forever, name="smach_view http", daemon=True).start()
    return server
