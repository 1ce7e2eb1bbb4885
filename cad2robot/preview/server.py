"""Preview server: the meshcat scene of a Scene, live on 127.0.0.1 or as one standalone page.

meshcat, tornado and zmq are imported here only; cad2robot.preview.scene makes what is shown.
"""

from __future__ import annotations

import asyncio
import contextlib
import html
import io
import json
import os
import sys
import threading
import warnings
import webbrowser
from pathlib import Path

import numpy as np

from compiler.program import PlannedProgram
from cad2robot.core.files import OutputError, write_atomically
from cad2robot.core.spatial import quaternion_xyzw

from .chart import chart_html
from .scene import FPS, MAX_FAILURES_LISTED, PreviewError, Scene, SceneItem, build_scene

LOCALHOST = "127.0.0.1"


# ---------------------------------------------------------------------------- meshcat


def _continuous(quats: np.ndarray) -> np.ndarray:
    """Flip signs along axis 0 so that neighbouring key frames interpolate the short way."""
    dots = np.einsum("f...k,f...k->f...", quats[1:], quats[:-1])
    flips = np.concatenate([np.ones((1,) + dots.shape[1:]), np.cumprod(np.where(dots < 0, -1.0, 1.0), axis=0)])
    return quats * flips[..., None]


def _meshcat_object(item: SceneItem):
    import meshcat.geometry as mg

    if item.primitive == "mesh":
        material = mg.MeshLambertMaterial(color=item.colour, opacity=item.opacity)
        return mg.Mesh(mg.TriangularMeshGeometry(item.vertices, item.faces), material)
    geometry = mg.PointsGeometry(np.asarray(item.vertices, dtype=np.float32).T)
    material = mg.LineBasicMaterial(color=item.colour)
    if item.primitive == "lines":
        return mg.LineSegments(geometry, material)
    return mg.Line(geometry, material)


def populate(vis, scene: Scene, fps: int = FPS) -> None:
    """Send the scene to a meshcat visualizer: objects, camera, and the robot's animation (autoplay, looping)."""
    from meshcat.animation import Animation, AnimationClip, AnimationTrack
    from meshcat.commands import SetAnimation

    root = vis["cad2robot"]
    root.delete()
    for item in scene.items:
        root[item.path].set_object(_meshcat_object(item))
    vis["/Background"].set_property("top_color", [0.96, 0.97, 0.98])
    vis["/Background"].set_property("bottom_color", [0.72, 0.76, 0.82])
    # meshcat's 20 m floor grid is drawn only far behind the part in headless Chromium's software
    # renderer (seen in the screenshots): a floating grid misleads more than it helps, and the
    # drawn table and part give the scale.
    vis["/Grid"].set_property("visible", False)
    # meshcat's camera sits in a y-up frame that its z-up scene root turns back: three.js world
    # (x, y, z) is meshcat's (x, z, -y). Its orbit controls look at the three.js origin; the pages
    # move that aim to the part with `camera_script`.
    eye = scene.camera_position
    vis["/Cameras/default/rotated/<object>"].set_property("position", [float(eye[0]), float(eye[2]), float(-eye[1])])

    # Nested bodies take their pose relative to the body before: a joint only turns its body, so
    # the relative position is constant and only the rotation needs key frames.
    world = scene.moving_poses
    local = world.copy()
    local[:, 1:] = np.linalg.inv(world[:, :-1]) @ world[:, 1:]
    frames = list(range(len(scene.frame_t)))
    quats = _continuous(quaternion_xyzw(local[:, :, :3, :3]))
    animation = Animation(default_framerate=fps)
    for k, path in enumerate(scene.moving):
        root[path].set_transform(local[0, k])
        clip = AnimationClip(fps=fps)
        positions = local[:, k, :3, 3]
        if np.ptp(positions, axis=0).max() > 1e-9:
            clip.tracks["position"] = AnimationTrack("position", "vector3", list(frames), positions.tolist())
        if np.ptp(quats[:, k], axis=0).max() > 1e-12:
            clip.tracks["quaternion"] = AnimationTrack("quaternion", "quaternion", list(frames), quats[:, k].tolist())
        if clip.tracks:
            animation.clips[root[path].path] = clip
    # Infinity repetitions: three.js LoopRepeat then plays the program over and over
    _send_single_precision(vis, SetAnimation(animation, play=True, repetitions=float("inf")))


def _send_single_precision(vis, command) -> None:
    """Send a command with 32-bit floats (as Visualizer.send does, which packs 64-bit ones).

    Key frames are most of a page's bytes; 32-bit floats keep positions to 0.1 um at 1 m.
    """
    import umsgpack

    data = command.lower()
    socket = vis.window.zmq_socket
    socket.send_multipart([data["type"].encode("utf-8"), data["path"].encode("utf-8"),
                           umsgpack.packb(data, force_float_precision="single")])
    socket.recv()


def legend_html(scene: Scene) -> str:
    """An HTML overlay (top left) naming each colour, with lengths in mm; for a failed plan, a red line
    saying so first, and each failure (numbered as its marker) with its text."""
    rows = "".join(
        f'<div><span style="display:inline-block;width:12px;height:12px;margin-right:6px;'
        f'vertical-align:middle;background:#{colour:06x}"></span>{html.escape(title)}'
        f'<span style="color:#555"> &mdash; {html.escape(detail)}</span></div>'
        for title, colour, detail in scene.legend
    )
    banner = ""
    if scene.failed:
        banner = ('<div id="cad2robot-plan-failed" style="color:#fff;background:#c62828;font-weight:bold;'
                  f'padding:2px 6px;margin:2px 0;border-radius:3px">{html.escape(scene.failure_banner)}</div>')
    return (
        '<div id="cad2robot-legend" style="position:absolute;left:8px;top:8px;z-index:10;'
        "background:rgba(255,255,255,0.85);padding:6px 10px;border-radius:4px;"
        'font:12px/1.5 sans-serif;color:#111;pointer-events:none;max-width:45vw;max-height:70vh;overflow:hidden">'
        f"<div style=\"font-weight:bold\">{html.escape(scene.title)}</div>{banner}"
        f"<div style=\"color:#555\">{scene.summary}</div>{rows}</div>"
    )


def _three(point) -> str:
    """A base-frame point in three.js world coordinates (meshcat's z-up root turns x, y, z into x, z, -y)."""
    x, y, z = (float(c) for c in point)
    return f"[{x:.6f}, {z:.6f}, {-y:.6f}]"


def camera_script(scene: Scene) -> str:
    """Aim meshcat's orbit controls at the scene's camera target (three.js world coordinates), and the
    view buttons: "frame the part" (the default view) and "frame the cell" (robot and part)."""
    x, y, z = (float(c) for c in scene.camera_target)
    views = {"part": (scene.camera_position, scene.camera_target)}
    if scene.cell_camera_position is not None:
        views["cell"] = (scene.cell_camera_position, scene.cell_camera_target)
    table = ",".join(f'"{name}": {{"eye": {_three(eye)}, "target": {_three(target)}}}'
                     for name, (eye, target) in views.items())
    buttons = "".join(
        f'<button id="cad2robot-view-{name}" type="button" onclick="cad2robotFrame(\'{name}\')">'
        f"frame the {name}</button>" for name in views
    )
    return (
        "<script>viewer.controls.target.set(" f"{x:.6f}, {z:.6f}, {-y:.6f}" ");"
        "viewer.controls.update();viewer.set_dirty();</script>"
        '<div id="cad2robot-views" style="position:absolute;left:8px;bottom:8px;z-index:11;font:12px sans-serif">'
        f"{buttons}</div>"
        f"<script>var cad2robotViews = {{{table}}};"
        "function cad2robotFrame(name) {"
        " var v = cad2robotViews[name];"
        ' viewer.set_property(["Cameras", "default", "rotated", "<object>"], "position", v.eye);'
        " viewer.controls.target.set(v.target[0], v.target[1], v.target[2]);"
        " viewer.controls.update(); viewer.set_dirty(); }</script>"
    )


def failure_labels_script(scene: Scene) -> str:
    """Labels on the failure markers of a failed plan ("1 joint_limit: axis 4 at ..."), kept on their
    markers by projecting them with meshcat's camera every frame."""
    marks = [m for m in scene.failure_marks[:MAX_FAILURES_LISTED] if m.position is not None]
    if not marks:
        return ""
    data = ",".join(f'{{"p": {_three(m.position)}, "text": {json.dumps(m.short)}, "n": {m.number}}}' for m in marks)
    return (
        "<script>(function () {"
        f" var marks = [{data}];"
        ' var pane = document.getElementById("meshcat-pane");'
        " var labels = marks.map(function (m) {"
        '  var d = document.createElement("div"); d.className = "cad2robot-failure-label";'
        '  d.setAttribute("data-failure", m.n); d.textContent = m.text;'
        '  d.style.cssText = "position:absolute;z-index:9;pointer-events:none;font:11px sans-serif;color:#fff;'
        'background:rgba(198,40,40,0.9);padding:1px 4px;border-radius:3px;white-space:nowrap;transform:translate(8px,-50%)";'
        "  document.body.appendChild(d); return d; });"
        " function place() {"
        "  var cam = viewer.camera, w = pane.clientWidth, h = pane.clientHeight;"
        "  marks.forEach(function (m, i) {"
        "   var v = new MeshCat.THREE.Vector3(m.p[0], m.p[1], m.p[2]).project(cam);"
        "   var shown = v.z < 1 && Math.abs(v.x) <= 1 && Math.abs(v.y) <= 1;"
        '   labels[i].style.display = shown ? "block" : "none";'
        '   labels[i].style.left = ((v.x + 1) / 2 * w) + "px"; labels[i].style.top = ((1 - v.y) / 2 * h) + "px"; });'
        "  requestAnimationFrame(place); }"
        " place(); })();</script>"
    )


def page_extra(scene: Scene) -> str:
    """What our pages add to meshcat's: the legend, the camera aim and view buttons, the failure
    labels and the joint chart (open by default for a failed plan)."""
    return (legend_html(scene) + camera_script(scene) + failure_labels_script(scene)
            + chart_html(scene.chart, open_=scene.failed))


def _dress(page: str, scene: Scene) -> str:
    """Put the title, the legend and the camera aim into a meshcat page."""
    page = page.replace("<title>MeshCat</title>", f"<title>{html.escape(scene.title)}</title>", 1)
    at = page.rfind("</body>")
    if at < 0:
        return page + page_extra(scene)
    return page[:at] + page_extra(scene) + page[at:]


class PreviewServer:
    """A meshcat server on 127.0.0.1 only (its web port and its zmq port), run on a background thread.

    meshcat's own bridge binds its web port on every interface (tornado's `listen(port)`);
    this one binds both ports to the loopback address, so the preview is never on the network.
    `port` is the web port (None: the first free one from 7000 on; 0: any free port).
    """

    def __init__(self, port: int | None = None):
        self._page_extra = ""
        self._title = "cad2robot preview"
        self._ready = threading.Event()
        self._error: BaseException | None = None
        self._bridge = None
        self._thread = threading.Thread(target=self._run, args=(port,), name="cad2robot-preview", daemon=True)
        self._thread.start()
        self._ready.wait(30)
        if self._error is not None:
            raise PreviewError(f"cannot start the preview server: {self._error}",
                               hint="choose another --port or stop what uses it")
        if self._bridge is None:
            raise PreviewError("the preview server did not start within 30 s")
        meshcat = _meshcat()
        with contextlib.redirect_stdout(io.StringIO()):  # meshcat prints its URL; serve() prints ours
            self.vis = meshcat.Visualizer(zmq_url=self._bridge.zmq_url)

    # -- server thread
    def _run(self, port):
        try:
            asyncio.set_event_loop(asyncio.new_event_loop())
            self._bridge = _make_bridge(self, port)
        except BaseException as error:  # reported to the caller's thread
            self._error = error
            self._ready.set()
            return
        self._ready.set()
        self._bridge.ioloop.start()
        self._bridge.close_sockets()
        self._bridge.ioloop.close(all_fds=False)

    @property
    def url(self) -> str:
        return self._bridge.web_url

    @property
    def web_port(self) -> int:
        return self._bridge.fileserver_port

    @property
    def zmq_port(self) -> int:
        return int(self._bridge.zmq_url.rsplit(":", 1)[1])

    def show(self, scene: Scene) -> None:
        self._page_extra = page_extra(scene)
        self._title = scene.title
        populate(self.vis, scene)

    def static_html(self, scene: Scene) -> str:
        return _dress(self.vis.static_html(), scene)

    def index_page(self) -> str:
        from meshcat.servers.zmqserver import VIEWER_HTML, VIEWER_ROOT

        with open(os.path.join(VIEWER_ROOT, VIEWER_HTML), encoding="utf-8") as f:
            page = f.read()
        page = page.replace("<title>MeshCat</title>", f"<title>{html.escape(self._title)}</title>", 1)
        at = page.rfind("</body>")
        return page[:at] + self._page_extra + page[at:]

    def close(self) -> None:
        if self._bridge is None:
            return
        try:
            self.vis.window.zmq_socket.close(linger=0)
        except Exception:
            pass
        self._bridge.ioloop.add_callback(self._bridge.ioloop.stop)
        self._thread.join(10)
        self._bridge = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _meshcat():
    with warnings.catch_warnings():  # meshcat imports zmq.eventloop.ioloop, deprecated since pyzmq 17
        warnings.simplefilter("ignore", DeprecationWarning)
        import meshcat
        import meshcat.servers.zmqserver  # noqa: F401
    return meshcat


def _make_bridge(server: PreviewServer, port):
    """meshcat's ZMQ <-> websocket bridge with both sockets on 127.0.0.1."""
    import tornado.web
    import zmq

    _meshcat()
    from meshcat.servers import zmqserver

    class LocalApplication(tornado.web.Application):
        http_server = None

        def listen(self, port, address="", **kwargs):
            self.http_server = super().listen(port, address=LOCALHOST, **kwargs)
            return self.http_server

    class IndexHandler(tornado.web.RequestHandler):
        def get(self):
            self.set_header("Cache-Control", "no-store")
            self.set_header("Content-Type", "text/html; charset=utf-8")
            self.write(server.index_page())

    class NoIcon(tornado.web.RequestHandler):
        def get(self):
            self.set_status(204)  # a 404 here would be a console error in the browser

    class QuietSocket(zmqserver.WebSocketHandler):
        # meshcat's handler prints every connection to stderr; the CLI prints only the URL
        def open(self):
            self.bridge.websocket_pool.add(self)
            self.bridge.send_scene(self)

        def on_close(self):
            self.bridge.websocket_pool.discard(self)

    class LocalBridge(zmqserver.ZMQWebSocketBridge):
        def make_app(self):
            return LocalApplication(
                [
                    (r"/static/(?:index\.html)?", IndexHandler),
                    (r"/static/(.*)", zmqserver.StaticFileHandlerNoCache,
                     {"path": zmqserver.VIEWER_ROOT, "default_filename": zmqserver.VIEWER_HTML}),
                    (r"/favicon\.ico", NoIcon),
                    (r"/", QuietSocket, {"bridge": self}),
                ],
                log_function=lambda handler: None,
            )

        def close_sockets(self):
            if self.app.http_server is not None:
                self.app.http_server.stop()
            self.zmq_stream.close()
            self.zmq_socket.close(linger=0)

    # zmq picks a free loopback port itself ("*"), so no port scanning races other previews
    bridge = LocalBridge(zmq_url=f"tcp://{LOCALHOST}:*", host=LOCALHOST, port=port)
    bridge.zmq_url = bridge.zmq_socket.getsockopt_string(zmq.LAST_ENDPOINT)
    if port == 0:
        bound = bridge.app.http_server._sockets
        bridge.fileserver_port = next(iter(bound.values())).getsockname()[1]
        bridge.web_url = f"http://{LOCALHOST}:{bridge.fileserver_port}/static/"
    return bridge


# ---------------------------------------------------------------------------- public API


def page_html(planned: PlannedProgram) -> str:
    """The preview as one standalone page (three.js inline, no server, works offline)."""
    scene = build_scene(planned)
    with PreviewServer(port=0) as server:
        server.show(scene)
        return server.static_html(scene)


def write_html(planned: PlannedProgram, path) -> str:
    """Write the standalone preview page (`page_html`) atomically; returns the path."""
    path = os.fspath(path)
    try:
        write_atomically({Path(path): page_html(planned).encode("utf-8")})
    except OutputError as error:
        raise PreviewError(f"cannot write the preview page {path}: {error.message.partition(': ')[2]}",
                           hint="choose a writable --html path") from None
    return path


def _has_browser() -> bool:
    if sys.platform in ("darwin", "win32"):
        return True
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def serve(planned: PlannedProgram, port: int | None = None, *, open_browser: bool = True, stop=None) -> None:
    """Show the preview on a meshcat server at 127.0.0.1 until Ctrl-C (or until `stop`, an Event, is set)."""
    scene = build_scene(planned)
    with PreviewServer(port=port) as server:
        # Ctrl-C is a normal stop from the moment the server runs: the user may press it while
        # the browser is being opened, not only while we wait
        try:
            server.show(scene)
            print(f"preview of {planned.name}: {server.url}  (Ctrl-C to stop)", flush=True)
            if open_browser and _has_browser():
                try:
                    webbrowser.open(server.url, new=2)
                except webbrowser.Error:
                    pass
            stop = stop or threading.Event()
            while not stop.wait(0.5):
                pass
        except KeyboardInterrupt:
            print("preview stopped", flush=True)

