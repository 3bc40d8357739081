# SPDX-License-Identifier: MIT
"""revolver.Device: the driver call by call, every status it can return as a DriverError naming
it, the device usable after each; two devices from two threads; Ctrl-C; the trace."""
import _thread
import threading

import numpy as np
import pytest

import revolver
from conftest import small_volume

LUT = np.array([[i / 255, 0.5, 1 - i / 255, i / 255 * 0.3, 1.0] for i in range(256)], np.float32)


def view(size=32):
    v = revolver.View()
    v.eye, v.center, v.up = (70, -40, 50), (12, 10, 8), (0, 0, 1)
    v.width = v.height = size
    return v


def ready_device(size=32, **options):
    d = revolver.Device(**options)
    d.upload_volume(small_volume())
    d.load_lut(LUT)
    d.set_view(view(size))
    d.set_mode(revolver.Mode())
    return d


def raises(status, call, *args):
    with pytest.raises(revolver.DriverError) as e:
        call(*args)
    assert e.value.status == status, str(e.value)
    assert status in str(e.value) and e.value.code == revolver.STATUS_NAMES.index(status)
    return e.value


def test_every_status_the_driver_gives_from_python_is_named():
    with revolver.Device() as d:
        raises("RV_ERR_NO_VOLUME", d.render_start)
        d.upload_volume(small_volume())
        d.load_lut(LUT)
        raises("RV_ERR_NO_VIEW", d.render_start)
        d.reset()
        raises("RV_ERR_NO_FRAME", d.read_frame)
        raises("RV_ERR_NOT_STARTED", d.wait)
        raises("RV_ERR_BAD_DIMS", d.upload_volume, np.zeros((513, 1, 1), np.uint8))
        raises("RV_ERR_BAD_DIMS", d.upload_volume, np.zeros((0, 4, 4), np.uint8))
        d.upload_volume(small_volume())
        raises("RV_ERR_NO_LUT", d.render_start)
        raises("RV_ERR_LUT_SIZE", d.load_lut, LUT[:100])
        d.load_lut(np.tile(LUT, (256, 1)))  # 65536 entries for an 8-bit volume: refused at render
        d.set_view(view())
        raises("RV_ERR_LUT_MISMATCH", d.render_start)
        bad = LUT.copy()
        bad[7, 3] = 2.0  # opacity above 1
        raises("RV_ERR_BAD_VALUE", d.load_lut, bad)
        d.load_lut(LUT)
        raises("RV_ERR_BAD_VIEW", d.set_view, view(0))
        raises("RV_ERR_BAD_VALUE", d.set_spacing, (1, 0, 1))
        raytrace_continuous = revolver.Mode()
        raytrace_continuous.raytrace = 1
        raytrace_continuous.model = revolver.Model.CONTINUOUS
        raises("RV_ERR_UNSUPPORTED", d.set_mode, raytrace_continuous)
        d.set_view(view())
        traced = revolver.Mode()
        traced.raytrace = 1
        d.set_mode(traced)
        raises("RV_ERR_NO_RAYTRACE", d.render_start)
        rt = revolver.Raytrace()
        assert rt.normals == revolver.Normals.PARALLEL_RAYS and rt.supersample == 1
        rt.delta = 50
        rt.supersample = 5  # more than 4 x 4 rays a pixel
        raises("RV_ERR_BAD_VALUE", d.set_raytrace, rt)
        rt.supersample = 2
        rt.normals = revolver.Normals.GRADIENT
        d.set_raytrace(rt)
        d.render_start()
        d.wait()
        assert d.frame_info_get().rays >= 4 * 32 * 32
        d.set_mode(revolver.Mode())
        d.render_start()
        raises("RV_ERR_BUSY", d.render_start)
        raises("RV_ERR_BUSY", d.frame_info_get)
        d.wait()
        frame = d.read_frame()
        assert frame.shape == (32, 32, 4) and frame[..., 3].max() > 0.1
        raises("RV_ERR_BAD_VALUE", d.set_cut_planes, [revolver.Plane((0, 0, 0), (0, 0, 0))])
        raises("RV_ERR_BAD_VALUE", d.set_cut_planes, [revolver.Plane()] * 7)
        t = revolver.Timing()
        t.dram_access_ps = 0
        raises("RV_ERR_BAD_VALUE", d.set_timing, t)
        # After every refusal the device renders the same frame again.
        assert np.array_equal(d.render(), frame)


def test_a_wait_shorter_than_the_frame_times_out_and_the_frame_goes_on():
    with ready_device(size=96) as d:
        d.render_start()
        raises("RV_ERR_TIMEOUT", d.wait, 1)
        d.wait()
        assert d.frame_info_get().rays == 96 * 96


def test_injected_faults_give_their_statuses_and_a_reset_recovers():
    with ready_device(size=32) as d:
        clean = d.render()
        d.set_upload_verify(True)
        for fault, status in (("bank-flip", "RV_ERR_BANK_CORRUPT"),
                              ("bad-burst", "RV_ERR_UPLOAD_CORRUPT"),
                              ("bus-error@3", "RV_ERR_BUS")):
            d.inject_fault(fault)
            assert not d.fault_fired()
            raises(status, d.upload_volume, small_volume())
            assert d.fault_fired()
            d.reset()  # verification off again, like everything else
            d.set_upload_verify(True)
        d.upload_volume(small_volume())
        d.load_lut(LUT)
        d.set_view(view())
        d.inject_fault("lost-irq")
        d.render_start()
        raises("RV_ERR_LOST_IRQ", d.wait)
        assert np.array_equal(d.render(), clean), "the next frame's interrupt arrives"
        with pytest.raises(ValueError, match="unknown fault"):
            d.inject_fault("meltdown")


def test_closed_device_and_bad_arguments_are_refused():
    d = revolver.Device()
    d.close()
    with pytest.raises(ValueError, match="closed"):
        d.render_start()
    d.close()  # twice is fine
    with revolver.Device() as d:
        with pytest.raises(ValueError, match="uint8, uint16 or int16"):
            d.upload_volume(np.zeros((4, 4, 4), np.float32))
        with pytest.raises(ValueError, match="N x 5"):
            d.load_lut(np.zeros((256, 4), np.float32))
    with pytest.raises(ValueError, match="nodes|virtual platform"):
        revolver.Device(nodes=0)


def test_a_bad_spacing_uploads_nothing_and_an_empty_lut_is_a_size_error():
    with revolver.Device() as d:
        before = d.transaction_counts()
        with pytest.raises(ValueError, match="spacing must be 3 numbers"):
            d.upload_volume(small_volume(), spacing=(1, 2))
        assert d.transaction_counts() == before  # nothing went to the platform
        raises("RV_ERR_LUT_SIZE", d.load_lut, np.zeros((0, 5), np.float32))


def test_the_drivers_checks_without_a_device():
    revolver.check_lut(LUT)
    raises("RV_ERR_LUT_SIZE", revolver.check_lut, np.zeros((10, 5), np.float32))
    bad = np.array(LUT, np.float32)
    bad[7, 3] = 1.5
    e = raises("RV_ERR_BAD_VALUE", revolver.check_lut, bad)
    assert "entry 7.opacity" in e.text and e.call == "check_lut"
    revolver.check_mode(revolver.Mode())
    mode = revolver.Mode()
    mode.model = revolver.Model.CONTINUOUS
    mode.raytrace = True
    e = raises("RV_ERR_UNSUPPORTED", revolver.check_mode, mode)
    assert "model" in e.text or "raytrace" in e.text
    mode.model = revolver.Model.DISCRETE
    revolver.check_mode(mode)  # ray tracing of the discrete model: the machine can
    section = revolver.Section()
    section.enabled = True
    section.plane = revolver.Plane((10, 10, 8), (0, 0, 1))
    e = raises("RV_ERR_UNSUPPORTED", revolver.check_mode, mode, section)
    assert "section" in e.text
    assert revolver.status_str(0) and revolver.status_str(6) != revolver.status_str(0)


def test_int16_is_stored_plus_32768_and_orders_agree():
    signed = (small_volume().astype(np.int16) - 100) * 3
    lut = np.tile(LUT, (256, 1))  # 65536 entries, indexed by value + 32768
    images = []
    big_endian = signed.astype(">i2")  # a file's byte order, as nibabel may give it
    for volume in (signed, np.ascontiguousarray(signed),
                   np.asfortranarray((signed.astype(np.int32) + 32768).astype(np.uint16)),
                   big_endian):
        with revolver.Device() as d:
            d.upload_volume(volume, spacing=(1, 1.5, 2))
            d.load_lut(lut)
            d.set_view(view())
            d.set_mode(revolver.Mode())
            images.append(d.render())
    assert all(np.array_equal(images[0], i) for i in images[1:])


def test_two_devices_on_two_threads_give_their_own_frames():
    alone = []
    for size in (40, 56):
        with ready_device(size) as d:
            alone.append(d.render())
    results = {}

    def run(i, size):
        with ready_device(size, threads=1) as d:
            for _ in range(3):
                results[i] = d.render()

    threads = [threading.Thread(target=run, args=(i, s)) for i, s in enumerate((40, 56))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert np.array_equal(results[0], alone[0]) and np.array_equal(results[1], alone[1])


def big_device():
    d = revolver.Device()
    x, y, z = np.meshgrid(*(np.arange(160),) * 3, indexing="ij")
    d.upload_volume(np.asfortranarray(((x * 3 + y * 5 + z * 7) % 251).astype(np.uint8)))
    d.load_lut(LUT)
    v = view(512)
    v.center = (80, 80, 80)
    v.eye = (500, -300, 350)
    d.set_view(v)
    continuous = revolver.Mode()
    continuous.model = revolver.Model.CONTINUOUS
    d.set_mode(continuous)
    return d


def test_ctrl_c_interrupts_a_wait_and_the_device_recovers():
    with big_device() as d:
        expected = d.render()
        timer = threading.Timer(0.05, _thread.interrupt_main)
        d.render_start()
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            d.wait()
        timer.join()
        raises("RV_ERR_BUSY", d.render_start)  # the frame is still started
        d.wait()  # and finishes
        assert np.array_equal(d.read_frame(), expected)
        d.render_start()
        threading.Timer(0.05, _thread.interrupt_main).start()
        with pytest.raises(KeyboardInterrupt):
            d.wait()
        d.reset()  # or the device is reset: then everything is set again
        raises("RV_ERR_NO_VOLUME", d.render_start)


def test_scene_render_is_interrupted_too():
    scene = revolver.Scene(model="continuous")  # the default scene: about half a second a frame
    threading.Timer(0.15, _thread.interrupt_main).start()
    with pytest.raises(KeyboardInterrupt):
        scene.render()


def test_trace_records_the_frames_transactions():
    with ready_device() as d:
        d.trace_set_filter(target="lut")
        d.trace_start()
        d.render()
        d.trace_stop()
        events = d.trace_events()
        assert events and len(events) == d.trace_count()
        assert all(e["target"] == "lut" and e["ok"] for e in events)
        beam = [e for e in events if e["initiator"] == "vmu_beam"]
        assert sum(e["length"] for e in beam) == 32 * 32  # a link's length is its rays
        counts = d.transaction_counts()
        assert counts["lut"] >= len(events) and counts["scu"] > 0
        assert d.stats_get()["computed_samples"] > 0 and d.time_ps > 0
