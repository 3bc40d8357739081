# SPDX-License-Identifier: MIT
"""The viewer's JSON API (docs/viewer.md) without a browser: a render and its report, a bad
request's 400 with the CLI's message, the fixed volume, superseded renders, paths outside the
page's files."""
import base64


def scene_of(server):
    status, doc = server.request("/api/scene")
    assert status == 200
    doc.pop("lut_points")
    doc.pop("presets")
    return doc


def test_render_returns_a_png_and_the_report(server):
    scene = scene_of(server)
    status, r = server.request("/api/render", {"client": "api", "seq": 1, "scale": 0.25, "scene": scene})
    assert status == 200, r
    assert (r["width"], r["height"]) == (128, 128)
    assert r["image_type"] == "image/png" and base64.b64decode(r["image"])[1:4] == b"PNG"
    status, r = server.request("/api/render", {"client": "api", "seq": 2, "scale": 0.25, "scene": scene,
                                               "format": "jpeg"})
    assert status == 200 and r["image_type"] == "image/jpeg"
    assert base64.b64decode(r["image"])[:2] == b"\xff\xd8", "a JPEG's start of image"
    assert r["report"]["rays"] == 128 * 128
    assert r["camera"]["width"] == 512, "the camera keeps the full size"
    status, last = server.request("/api/report")
    assert status == 200 and last["rays"] == 128 * 128


def test_a_bad_request_gets_400_with_the_scene_message(server):
    scene = scene_of(server)
    scene["camera"]["fov_deg"] = -5
    status, r = server.request("/api/render", {"scene": scene})
    assert status == 400 and "camera.fov_deg" in r["error"], r
    status, r = server.request("/api/render", b"{not json")
    assert status == 400 and "not JSON" in r["error"], r
    scene = scene_of(server)
    scene["volume"] = {"phantom": "radial-ball", "dims": [8, 8, 8]}
    status, r = server.request("/api/render", {"scene": scene})
    assert status == 400 and "volume" in r["error"], r
    status, r = server.request("/api/render", {"scene": scene_of(server), "scale": 2})
    assert status == 400 and "scale" in r["error"], r
    status, r = server.request("/api/render", {"scene": scene_of(server), "format": "gif"})
    assert status == 400 and "format" in r["error"], r
    # ... and it keeps serving.
    status, r = server.request("/api/render", {"scene": scene_of(server), "scale": 0.125})
    assert status == 200 and r["width"] == 64


def test_an_older_render_of_a_client_is_superseded(server):
    scene = scene_of(server)
    status, r = server.request("/api/render", {"client": "sup", "seq": 5, "scale": 0.125, "scene": scene})
    assert status == 200 and not r["superseded"]
    status, r = server.request("/api/render", {"client": "sup", "seq": 4, "scale": 0.125, "scene": scene})
    assert status == 200 and r["superseded"], "a newer one was asked for already"
    status, r = server.request("/api/render", {"client": "other", "seq": 1, "scale": 0.125, "scene": scene})
    assert status == 200 and not r["superseded"], "each client has its own order"


def test_only_the_pages_files_are_served(server):
    for path in ["/etc/passwd", "/../CMakeLists.txt", "/nothing.js", "/viewer.js.bak"]:
        status, r = server.request(path)
        assert status in (400, 404), (path, status)
    status, r = server.request("/api/volume")
    assert status == 200 and r["dims"] == [256, 256, 256] and len(r["histogram"]["counts"]) == 64


def test_other_hosts_and_other_pages_are_refused(server):
    port = server.url.rstrip("/").rsplit(":", 1)[1]
    status, r = server.request("/api/scene", headers={"Host": f"attacker.example:{port}"})
    assert status == 403 and "loopback" in r["error"], "a DNS name rebound to 127.0.0.1"
    status, r = server.request("/api/render", {"scene": scene_of(server)},
                               headers={"Origin": "http://attacker.example"})
    assert status == 403, "another web page's POST"
    status, r = server.request("/api/scene", headers={"Host": f"localhost:{port}"})
    assert status == 200


def test_a_request_reads_no_files(server):
    scene = scene_of(server)
    scene["lut"] = {"slicer": "/etc/passwd"}
    status, r = server.request("/api/render", {"scene": scene})
    assert status == 400 and "reads no files" in r["error"], r
    try:
        status, r = server.request("/api/render", b"x" * (9 << 20))
    except OSError:  # the server may close before the client has sent it all
        status = 413
    assert status == 413, "a body beyond 8 MiB"


def test_the_scene_document_renders_as_it_is(server):
    """docs/viewer.md's curl example: /api/scene's answer sent back whole (with its extra keys)."""
    status, doc = server.request("/api/scene")
    assert status == 200 and "presets" in doc and "lut_points" in doc
    status, r = server.request("/api/render", {"scene": doc, "scale": 0.125})
    assert status == 200, r
