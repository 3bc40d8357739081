# SPDX-License-Identifier: MIT
"""The viewer in a real browser (issue 16): the frame, orbiting by dragging, the transfer-function
editor, the model switch with the machine panel's figures, a bad value's error, and a console
with no errors and no failed request."""


def test_the_page_shows_a_frame_of_the_volume(page):
    assert page.lit_pixels() > 5000, "a non-blank frame"
    assert page.page.text_content("#sim-ms") == "125.8 ms", "the default scene: continuous, 512 x 512"
    assert page.errors == [] and page.failed == []


def test_dragging_orbits_the_volume(page):
    before_image, before_eye = page.image(), page.page.evaluate("window.viewer.scene.camera.eye")
    box = page.page.locator("#frame").bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    shown = page.frames()
    page.page.mouse.move(x, y)
    page.page.mouse.down()
    for step in range(1, 9):
        page.page.mouse.move(x + 10 * step, y + 3 * step)
    page.page.mouse.up()
    page.settle(shown + 1)
    assert page.page.evaluate("document.getElementById('frame').dataset.scale") == "1", \
        "the full frame follows the release"
    assert page.page.evaluate("window.viewer.scene.camera.eye") != before_eye
    assert page.image() != before_image
    assert page.errors == [] and page.failed == []


def test_moving_a_transfer_function_point_changes_the_image(page):
    before = page.image()
    g = page.page.evaluate("""() => { const p = window.viewer.points[4];
        const c = document.getElementById('tf'), r = c.getBoundingClientRect();
        const [lo, hi] = window.viewer.volume.value_range;
        return {x: r.left + (p[0] - lo) / (hi - lo) * r.width,
                y: r.top + (c.height - 4 - p[4] * (c.height - 8)) * r.height / c.height}; }""")
    shown = page.frames()
    page.page.mouse.move(g["x"], g["y"])
    page.page.mouse.down()
    page.page.mouse.move(g["x"], g["y"] - 40, steps=4)
    page.page.mouse.up()
    page.settle(shown + 1)
    assert page.page.evaluate("window.viewer.scene.lut.points[4][4]") > 0.2
    assert page.image() != before
    assert page.errors == [] and page.failed == []


def test_the_model_switch_changes_the_simulated_time(page):
    assert page.page.text_content("#sim-ms") == "125.8 ms"
    shown = page.frames()
    page.page.select_option("#model", "discrete")
    page.settle(shown + 1)
    assert page.page.text_content("#sim-ms") == "41.9 ms", "160 ns a ray instead of 480 ns"
    assert page.page.text_content("#rays").startswith("262144 /")
    page.page.select_option("#shading", "gradient")
    page.settle(shown + 2)
    stalls = page.page.text_content("#stalls").split(" / ")
    assert int(stalls[1]) > 0, "gradient shading's reads cost cycles"
    assert page.errors == [] and page.failed == []


def test_a_bad_value_shows_the_error_and_the_server_keeps_serving(page):
    shown = page.frames()
    page.page.fill("#fov", "0")
    page.page.dispatch_event("#fov", "change")
    page.page.wait_for_selector("#error:not([hidden])")
    message = page.page.text_content("#error")
    assert "fov_deg" in message, message
    page.page.fill("#fov", "35")
    page.page.dispatch_event("#fov", "change")
    page.settle(shown + 1)
    assert page.page.is_hidden("#error")
    # The 400 itself is logged by the browser; nothing else is.
    assert [e for e in page.errors if "status of 400" not in e] == []
    assert page.failed == []


def test_two_tabs_keep_their_own_settings(browser, server):
    from conftest import Page
    first, second = Page(browser, server.url), Page(browser, server.url)
    try:
        shown = second.frames()
        second.page.select_option("#model", "discrete")
        second.settle(shown + 1)
        shown = first.frames()
        first.page.select_option("#size", "256")
        first.settle(shown + 1)
        assert first.page.text_content("#sim-ms") == "31.5 ms", "continuous, 256 x 256: its own model"
        assert second.page.text_content("#sim-ms") == "41.9 ms"
        assert first.page.evaluate("window.viewer.client") != second.page.evaluate("window.viewer.client")
        assert first.errors == [] and second.errors == [] and first.failed == [] and second.failed == []
    finally:
        first.page.close()
        second.page.close()
