"""MoveNet contract detection, letterbox preprocessing and its inverse, decoding, thresholds, crops.

Generated models (movenet_fixtures) put a person where a colour channel peaks, so a dot drawn at a
known pixel must come back at that pixel through preprocessing, inference and decoding. The real
SinglePose model in ../shared/models is tested on the real photos in ../shared/images when present.
"""
import json
import os
from collections import namedtuple
from pathlib import Path

import cv2
import numpy as np
import pytest

from human_tracker.core.keypoints import LEFT_HIP, RIGHT_HIP, select_joint
from human_tracker.core.pose_estimator import (MULTIPOSE, SINGLEPOSE, ModelLoadError, PoseEstimator,
                                               create_session, detect_contract, letterbox)
from human_tracker.core.pose_params import PoseDetectorParams
from movenet_fixtures import (draw_dot, make_multipose_model, make_singlepose_model,
                              make_wrong_contract_model)

Arg = namedtuple("Arg", "name shape type")
PARAMS = PoseDetectorParams()


def shared_dir() -> Path:
    env = os.environ.get("SOCIAL_NAV_SHARED")
    return Path(env) if env else Path(__file__).resolve().parents[4] / "shared"


def hip_uv(pose):
    return 0.5 * (pose.keypoints[LEFT_HIP] + pose.keypoints[RIGHT_HIP])


# --- contract detection ------------------------------------------------------------------------------

@pytest.mark.parametrize("size, dtype", [(192, "uint8"), (256, "int32")])
def test_singlepose_contract_read_from_model_metadata(tmp_path, size, dtype):
    est = PoseEstimator.from_path(str(make_singlepose_model(tmp_path / "s.onnx", size, dtype)), PARAMS)
    assert est.spec.kind == SINGLEPOSE and est.needs_crops
    assert (est.spec.input_height, est.spec.input_width) == (size, size)
    assert est.spec.input_dtype == (np.uint8 if dtype == "uint8" else np.int32)


def test_multipose_contract_static_and_dynamic(tmp_path):
    dynamic = PoseEstimator.from_path(str(make_multipose_model(tmp_path / "d.onnx")), PARAMS)
    static = PoseEstimator.from_path(str(make_multipose_model(tmp_path / "s.onnx", 192, 256)), PARAMS)
    assert dynamic.spec.kind == static.spec.kind == MULTIPOSE and not dynamic.needs_crops
    assert dynamic.spec.input_height is None
    assert (static.spec.input_height, static.spec.input_width) == (192, 256)


@pytest.mark.parametrize("inputs, outputs, reason", [
    ([Arg("x", [1, 192, 192, 3], "tensor(int32)")], [Arg("y", [1, 6, 56], "tensor(float)")], "long side 256"),
    ([Arg("x", [1, 250, 256, 3], "tensor(int32)")], [Arg("y", [1, 6, 56], "tensor(float)")], "multiples of 32"),
    ([Arg("x", [1, 256, 256, 3], "tensor(uint8)")], [Arg("y", [1, 6, 56], "tensor(float)")], "int32"),
    ([Arg("x", [1, 224, 224, 3], "tensor(uint8)")], [Arg("y", [1, 1, 17, 3], "tensor(float)")], "192x192"),
    ([Arg("x", [1, 3, 192, 192], "tensor(uint8)")], [Arg("y", [1, 1, 17, 3], "tensor(float)")], r"\[1,H,W,3\]"),
    ([Arg("x", [1, 192, 192, 3], "tensor(float)")], [Arg("y", [1, 1, 17, 3], "tensor(float)")], "int32 nor uint8"),
    ([Arg("x", [1, 192, 192, 3], "tensor(uint8)")], [Arg("y", [1, 17, 3], "tensor(float)")], "no float32 output"),
])
def test_contract_violations_refused_with_reason_and_expected_contract(inputs, outputs, reason):
    with pytest.raises(ModelLoadError, match=reason) as err:
        detect_contract(inputs, outputs, "bad.onnx")
    assert "bad.onnx" in str(err.value) and "MultiPose Lightning" in str(err.value)


def test_missing_model_file_error_names_file_and_contract(tmp_path):
    missing = tmp_path / "nope" / "movenet.onnx"
    with pytest.raises(ModelLoadError, match="not found") as err:
        create_session(str(missing))
    assert str(missing) in str(err.value) and "[1,6,56]" in str(err.value)


def test_corrupt_model_file_error_names_file(tmp_path):
    corrupt = tmp_path / "corrupt.onnx"
    corrupt.write_bytes(b"\x08\x07this is not a protobuf" * 50)
    with pytest.raises(ModelLoadError, match="cannot be loaded") as err:
        create_session(str(corrupt))
    assert str(corrupt) in str(err.value)


def test_valid_onnx_with_wrong_contract_refused(tmp_path):
    with pytest.raises(ModelLoadError, match="classifier.onnx"):
        PoseEstimator.from_path(str(make_wrong_contract_model(tmp_path / "classifier.onnx")), PARAMS)


# --- preprocessing -----------------------------------------------------------------------------------

def test_letterbox_scales_keeping_aspect_and_pads_symmetrically():
    image = np.full((480, 640, 3), 200, np.uint8)
    tensor, geo = letterbox(image, (0, 0, 640, 480), 192, 192, np.int32)
    assert tensor.shape == (1, 192, 192, 3) and tensor.dtype == np.int32
    assert (geo.scale_x, geo.scale_y, geo.pad_x, geo.pad_y) == (0.3, 0.3, 0, 24)
    assert np.all(tensor[0, :24] == 0) and np.all(tensor[0, 24 + 144:] == 0)
    assert np.all(tensor[0, 24:24 + 144] == 200)


@pytest.mark.parametrize("width, height, expected", [(640, 480, (192, 256)), (1116, 600, (160, 256)),
                                                     (480, 640, (256, 192)), (1280, 720, (160, 256))])
def test_dynamic_multipose_input_has_long_side_256_and_multiples_of_32(tmp_path, width, height, expected):
    est = PoseEstimator.from_path(str(make_multipose_model(tmp_path / "m.onnx")), PARAMS)
    assert est.spec.input_size_for(width, height) == expected


@pytest.mark.parametrize("kind, shape", [("single192", (480, 640)), ("single256", (720, 1080)),
                                         ("multi", (480, 640)), ("multi", (600, 1116)),
                                         ("multi_static", (480, 640)), ("single192", (640, 360))])
@pytest.mark.parametrize("dot", [(37, 51), (301, 222), (333, 400)])
def test_dot_comes_back_at_its_pixel_through_letterbox_and_inverse(tmp_path, kind, shape, dot):
    path = {"single192": lambda: make_singlepose_model(tmp_path / "m.onnx", 192, "uint8"),
            "single256": lambda: make_singlepose_model(tmp_path / "m.onnx", 256, "int32"),
            "multi": lambda: make_multipose_model(tmp_path / "m.onnx"),
            "multi_static": lambda: make_multipose_model(tmp_path / "m.onnx", 256, 256)}[kind]()
    est = PoseEstimator.from_path(str(path), PARAMS)
    image = draw_dot(np.zeros(shape + (3,), np.uint8), dot[0], dot[1], 0, radius=4)
    poses = est.estimate(image).poses
    assert len(poses) == 1
    in_h, in_w = est.spec.input_size_for(shape[1], shape[0])
    pixel = max(shape[1] / in_w, shape[0] / in_h)  # one input pixel in image pixels
    np.testing.assert_allclose(hip_uv(poses[0]), dot, atol=pixel + 0.5)


def test_multipose_decodes_two_people_with_boxes_and_scores(tmp_path):
    est = PoseEstimator.from_path(str(make_multipose_model(tmp_path / "m.onnx", person_score=0.8)), PARAMS)
    image = np.zeros((480, 640, 3), np.uint8)
    draw_dot(image, 150, 300, channel=0)
    draw_dot(image, 500, 260, channel=1)
    poses = sorted(est.estimate(image).poses, key=lambda p: p.keypoints[0, 0])
    assert len(poses) == 2
    for pose, (u, v) in zip(poses, [(150, 300), (500, 260)]):
        np.testing.assert_allclose(hip_uv(pose), (u, v), atol=3.0)
        assert pose.score == pytest.approx(0.8, abs=1e-5)
        # box is (yn -+ 0.1, xn -+ 0.05) over a 256x192 input of a 640x480 image (2.5 px per input px)
        np.testing.assert_allclose(pose.box, [u - 32, v - 48, u + 32, v + 48], atol=3.0)
        # knees are 0.1 of the input height below the hips: 48 image pixels
        np.testing.assert_allclose(pose.keypoints[13, 1] - pose.keypoints[11, 1], 48.0, atol=1e-3)


def test_person_threshold_drops_faint_people(tmp_path):
    est = PoseEstimator.from_path(str(make_multipose_model(tmp_path / "m.onnx", person_score=0.8)),
                                  PoseDetectorParams(person_threshold=0.5))
    image = np.zeros((480, 640, 3), np.uint8)
    draw_dot(image, 150, 300, channel=0)
    image[250:258, 500:508, 1] = 100  # person score 0.8 * 100 / 255 = 0.31
    poses = est.estimate(image).poses
    assert len(poses) == 1 and hip_uv(poses[0])[0] == pytest.approx(150, abs=3)


def test_singlepose_crop_maps_keypoints_back_with_crop_offset(tmp_path):
    est = PoseEstimator.from_path(str(make_singlepose_model(tmp_path / "s.onnx")), PARAMS)
    image = draw_dot(np.zeros((480, 640, 3), np.uint8), 420, 250, 0, radius=2)
    result = est.estimate(image, [(380, 100, 480, 400)])
    assert result.passes == 1 and len(result.poses) == 1
    # crop 100x300 -> scale 0.64, one input pixel = 1.56 image pixels
    np.testing.assert_allclose(hip_uv(result.poses[0]), (420, 250), atol=2.1)


def test_singlepose_crop_without_person_gives_no_pose(tmp_path):
    est = PoseEstimator.from_path(str(make_singlepose_model(tmp_path / "s.onnx")), PARAMS)
    image = draw_dot(np.zeros((480, 640, 3), np.uint8), 420, 250, 0)
    assert est.estimate(image, [(0, 0, 200, 200)]).poses == []


def test_same_person_from_full_frame_and_crop_reported_once(tmp_path):
    est = PoseEstimator.from_path(str(make_singlepose_model(tmp_path / "s.onnx")), PARAMS)
    image = draw_dot(np.zeros((480, 640, 3), np.uint8), 300, 200, 0)
    # The fixture's skeleton scales with the input, so the crop keeps the full frame's scale (0.3)
    # for the two passes to see the same skeleton, as a real model would.
    result = est.estimate(image, [(0, 0, 640, 480), (0, 60, 640, 420)])
    assert result.passes == 2 and len(result.poses) == 1


def test_crops_outside_or_empty_are_skipped_and_clipped(tmp_path):
    est = PoseEstimator.from_path(str(make_singlepose_model(tmp_path / "s.onnx")), PARAMS)
    image = draw_dot(np.zeros((480, 640, 3), np.uint8), 630, 240, 0, radius=2)
    result = est.estimate(image, [(700, 0, 900, 480), (300, 300, 300, 400), (560, -50, 700, 530)])
    assert result.passes == 1 and len(result.poses) == 1
    np.testing.assert_allclose(hip_uv(result.poses[0]), (630, 240), atol=3.5)


def test_stage_timings_are_reported(tmp_path):
    est = PoseEstimator.from_path(str(make_singlepose_model(tmp_path / "s.onnx")), PARAMS)
    timing = est.estimate(np.zeros((480, 640, 3), np.uint8)).timing
    assert timing.preprocess_s > 0 and timing.inference_s > 0 and timing.postprocess_s >= 0


# --- real model on real photos -------------------------------------------------------------------------

REAL_MODELS = ["movenet_singlepose_lightning_int8_4.onnx",
               "movenet_singlepose_lightning_int8_4_dequantized_fp32.onnx"]
LEG_KEYPOINTS = slice(11, 17)


def real_estimator(name):
    path = shared_dir() / "models" / name
    if not path.is_file():
        pytest.skip(f"real MoveNet model {path} not present (see ../shared/models/README.md)")
    return PoseEstimator.from_path(str(path), PARAMS)


def real_photo(name):
    path = shared_dir() / "images" / name
    if not path.is_file():
        pytest.skip(f"photo {path} not present (see ../shared/images/README.md)")
    return np.ascontiguousarray(cv2.imread(str(path))[:, :, ::-1])


def assert_legs_inside(pose, box, min_score=0.29):
    """Hips, knees and ankles are all confident and fall inside the hand-measured legs box.

    ``min_score`` admits the 0.299 step of the int8 model's coarse scores (0.299, 0.365, 0.43, ...),
    since a score one step lower than measured here is within onnxruntime version differences.
    """
    legs = pose.keypoints[LEG_KEYPOINTS]
    assert np.all(pose.scores[LEG_KEYPOINTS] >= min_score), pose.scores[LEG_KEYPOINTS]
    u0, v0, u1, v1 = box
    inside = (legs[:, 0] >= u0) & (legs[:, 0] <= u1) & (legs[:, 1] >= v0) & (legs[:, 1] <= v1)
    assert np.all(inside), legs


@pytest.mark.parametrize("model", REAL_MODELS)
def test_real_model_puts_skier_legs_on_coco_ground_truth(model):
    est = real_estimator(model)
    image = real_photo("skier_coco785_ccby2.jpg")
    truth_file = shared_dir() / "images" / "mmpose_test_coco.json"
    truth = json.loads(truth_file.read_text())
    ann = next(a for a in truth["annotations"] if a["image_id"] == 785)
    gt = np.array(ann["keypoints"], float).reshape(17, 3)[LEG_KEYPOINTS, :2]
    poses = est.estimate(image).poses
    assert len(poses) == 1
    error = np.linalg.norm(poses[0].keypoints[LEG_KEYPOINTS] - gt, axis=1)
    # 10 % of the 347 px tall person box (int8 outputs vary between onnxruntime versions)
    assert np.all(error < 0.1 * ann["bbox"][3]), error
    assert select_joint(poses[0], PARAMS.keypoint_threshold).name == "hip"


@pytest.mark.parametrize("model", REAL_MODELS)
@pytest.mark.parametrize("photo, legs_box", [
    # hand-measured on the photos: hips to feet of the person, pixels (u0, v0, u1, v1)
    ("indoor_standing_codait_cc0.jpg", (440, 280, 640, 590)),
    ("indoor_warrior_codait_cc0.jpg", (340, 370, 740, 610)),
])
def test_real_model_puts_legs_on_single_person_photos(model, photo, legs_box):
    poses = real_estimator(model).estimate(real_photo(photo)).poses
    assert len(poses) == 1
    assert_legs_inside(poses[0], legs_box)


@pytest.mark.parametrize("model", REAL_MODELS)
def test_real_model_finds_both_standing_men_of_street_photo_via_crops(model):
    est = real_estimator(model)
    image = real_photo("street_3people_usgov_pd.jpg")
    # Candidate columns as LiDAR tracks would give them (hand-measured person boxes plus margin).
    men = {"blue shirt": ((150, 170, 310, 470), (190, 290, 275, 450)),
           "red cap": ((330, 190, 520, 510), (365, 320, 440, 495))}
    full = [0, 0, image.shape[1], image.shape[0]]
    result = est.estimate(image, [tuple(full)] + [crop for crop, _ in men.values()])
    assert result.passes == 3
    for name, (_, legs_box) in men.items():
        joints = [(p, select_joint(p, PARAMS.keypoint_threshold)) for p in result.poses]
        on_man = [p for p, j in joints if j is not None and legs_box[0] <= j.uv[0] <= legs_box[2]]
        assert len(on_man) == 1, f"{name}: {[hip_uv(p) for p in result.poses]}"
        assert_legs_inside(on_man[0], legs_box)
