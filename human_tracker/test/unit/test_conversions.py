"""sensor_msgs/Image <-> numpy without cv_bridge: encodings, row padding, byte order, bad messages."""
import numpy as np
import pytest

sensor_msgs = pytest.importorskip("sensor_msgs.msg", reason="sensor_msgs (ROS) python messages not importable")

from human_tracker.core.depth_projection import IntrinsicsError  # noqa: E402
from human_tracker.ros.conversions import (ImageEncodingError, camera_info_to_intrinsics,  # noqa: E402
                                           image_to_depth, image_to_numpy, image_to_rgb, numpy_to_image)

RNG = np.random.default_rng(0)
RGB = RNG.integers(0, 256, (4, 5, 3), dtype=np.uint8)


def make_image(array: np.ndarray, encoding: str, pad: int = 0, bigendian: bool = False):
    msg = sensor_msgs.Image()
    msg.height, msg.width = array.shape[:2]
    msg.encoding = encoding
    order = ">" if bigendian else "<"
    rows = np.ascontiguousarray(array, dtype=array.dtype.newbyteorder(order)).reshape(msg.height, -1)
    raw = rows.view(np.uint8).reshape(msg.height, -1)
    raw = np.hstack([raw, np.full((msg.height, pad), 0xAB, np.uint8)])
    msg.step = raw.shape[1]
    msg.is_bigendian = int(bigendian)
    msg.data = raw.tobytes()
    return msg


@pytest.mark.parametrize("encoding, array, rgb", [
    ("rgb8", RGB, RGB),
    ("bgr8", RGB[:, :, ::-1], RGB),
    ("rgba8", np.dstack([RGB, np.full((4, 5), 7, np.uint8)]), RGB),
    ("bgra8", np.dstack([RGB[:, :, ::-1], np.full((4, 5), 7, np.uint8)]), RGB),
    ("mono8", RGB[:, :, 0], np.repeat(RGB[:, :, :1], 3, axis=2)),
])
@pytest.mark.parametrize("pad", [0, 3])
def test_colour_encodings_give_rgb_honouring_row_padding(encoding, array, rgb, pad):
    out = image_to_rgb(make_image(np.ascontiguousarray(array), encoding, pad))
    assert out.dtype == np.uint8 and out.flags["C_CONTIGUOUS"]
    np.testing.assert_array_equal(out, rgb)


@pytest.mark.parametrize("encoding, dtype", [("16UC1", np.uint16), ("32FC1", np.float32)])
@pytest.mark.parametrize("bigendian", [False, True])
@pytest.mark.parametrize("pad", [0, 4])
def test_depth_encodings_honour_byte_order_and_step(encoding, dtype, bigendian, pad):
    depth = (RNG.random((6, 7)) * 5000).astype(dtype)
    out = image_to_depth(make_image(depth, encoding, pad, bigendian))
    assert out.dtype == np.dtype(dtype) and out.dtype.isnative
    np.testing.assert_array_equal(out, depth)


@pytest.mark.parametrize("encoding, array", [("rgb8", RGB), ("16UC1", np.arange(20, dtype=np.uint16).reshape(4, 5)),
                                             ("32FC1", np.linspace(0, 3, 20, dtype=np.float32).reshape(4, 5))])
def test_numpy_to_image_round_trips(encoding, array):
    msg = numpy_to_image(array, encoding, "camera_color_optical_frame")
    assert msg.header.frame_id == "camera_color_optical_frame" and msg.step == array.strides[0]
    np.testing.assert_array_equal(image_to_numpy(msg), array)


def test_unsupported_encoding_raises_naming_it():
    msg = make_image(RGB, "rgb8")
    msg.encoding = "yuv422"
    with pytest.raises(ImageEncodingError, match="yuv422"):
        image_to_numpy(msg)


def test_depth_encoding_given_as_colour_and_vice_versa_is_refused():
    with pytest.raises(ImageEncodingError, match="colour image encoding '16UC1'"):
        image_to_rgb(make_image(np.zeros((2, 2), np.uint16), "16UC1"))
    with pytest.raises(ImageEncodingError, match="depth image encoding 'rgb8'"):
        image_to_depth(make_image(RGB, "rgb8"))


def test_truncated_data_and_short_step_are_refused():
    msg = make_image(RGB, "rgb8")
    msg.data = msg.data[:-1]
    with pytest.raises(ImageEncodingError, match="bytes"):
        image_to_numpy(msg)
    msg = make_image(RGB, "rgb8")
    msg.step = 14
    with pytest.raises(ImageEncodingError, match="step"):
        image_to_numpy(msg)
    with pytest.raises(ImageEncodingError, match="shape"):
        numpy_to_image(np.zeros((2, 2, 3), np.uint8), "mono8")


def test_camera_info_to_intrinsics_and_uncalibrated_info_refused():
    info = sensor_msgs.CameraInfo()
    info.width, info.height = 640, 480
    info.K = [615.0, 0, 321.0, 0, 616.0, 239.0, 0, 0, 1]
    info.D = [0.0] * 5
    info.distortion_model = "plumb_bob"
    k = camera_info_to_intrinsics(info)
    assert (k.fx, k.fy, k.cx, k.cy, k.width, k.height) == (615.0, 616.0, 321.0, 239.0, 640, 480)
    assert not k.has_distortion
    info.K = [0.0] * 9
    with pytest.raises(IntrinsicsError):
        camera_info_to_intrinsics(info)
