# leg_detector node parameters (private namespace ~). Mirrors
# human_tracker/src/human_tracker/core/leg_params.py (LegDetectorParams); a unit test checks that
# every key and default here equals the dataclass. Unknown or out-of-range keys stop the node at
# startup with the key named.

# Euclidean gap between consecutive valid beams that starts a new cluster.
# unit: m; range: > 0; default: 0.13 (the value the training labels were made with)
cluster_distance: 0.13

# Clusters with fewer points are ignored.
# unit: points; range: integer >= 3 (the features need three points); default: 3
min_points_per_cluster: 3

# Clusters whose median point is farther from the laser are not classified.
# unit: m; range: > 0; default: 8.0
max_detect_distance: 8.0

# A cluster is a leg when the classifier's leg probability is at least this.
# unit: probability; range: [0, 1]; default: 0.433 (chosen by train_leg_classifier on the training
# blocks: out-of-fold per-cluster FPR <= 2 %, see models/leg_classifier_MODEL_CARD.md "Thresholds")
leg_probability_threshold: 0.433

# Two legs whose centres are at most this far apart form one person (at their midpoint).
# A walking person's legs are up to ~0.75 m apart mid-stride (social_sim gait; angusleigh/leg_tracker
# pairs up to 0.8 m too).
# unit: m; range: > 0; default: 0.8
max_leg_pair_distance: 0.8

# A person seen as a single leg gets confidence = leg probability * this (pairs get
# 1 - (1 - p1)(1 - p2)).
# unit: factor; range: (0, 1]; default: 0.5
lone_leg_confidence_scale: 0.5

# Whether a leg without a partner is reported as a (low-confidence) person.
# unit: bool; default: true
publish_lone_legs: true

# A leg without a partner is reported (as a person) at this leg probability, or near a person
# reported confidently a moment ago (lone_leg_track_memory below). Higher than
# leg_probability_threshold = fewer false people (one leg-like cluster alone is often furniture) but
# fewer people found (about half of the real labelled scans show the person as one cluster); 1.0 =
# a lone leg is reported only near a recent confident person; the model card's "Thresholds" table
# gives the trade-off.
# unit: probability; range: [0, 1]; default: 0.98 (chosen by train_leg_classifier on the training
# blocks: fewest out-of-fold person errors, (1 - person recall) + false people per empty-room scan,
# at <= 2 people per scan; ties within 0.025 go to the lowest threshold)
lone_leg_probability_threshold: 0.98

# Standard deviation added isotropically to every detection's covariance (on top of the cluster
# spread).
# unit: m; range: > 0; default: 0.05
position_std_floor: 0.05

# Extra isotropic standard deviation of a lone-leg person: the body centre is beside the leg.
# unit: m; range: >= 0; default: 0.15
lone_leg_position_std: 0.15

# A lone leg below lone_leg_probability_threshold (but at least leg_probability_threshold) is still
# reported when a confident person (a pair of legs, or a lone leg at lone_leg_probability_threshold)
# was reported within lone_leg_track_radius of it in the last lone_leg_track_memory seconds: a walker
# whose other leg is hidden stays visible, a lone chair leg in an empty room does not. Only confident
# people refresh the memory. Needs the scan stamps (the node uses the header stamp).
# unit: s; range: >= 0 (0 = no memory); default: 2.0 (chosen by train_leg_classifier on the training
# blocks with lone_leg_probability_threshold, see models/leg_classifier_MODEL_CARD.md "Thresholds")
lone_leg_track_memory: 2.0

# How near a lone leg must be to a remembered confident person (scan frame; absorbs a step and the
# robot's own motion over the memory).
# unit: m; range: > 0; default: 0.5
lone_leg_track_radius: 0.5

# ONNX leg classifier file; empty = the package's models/leg_classifier.onnx.
# unit: path; default: ""
model_path: ""

# onnxruntime intra-op threads for the classifier.
# unit: threads; range: integer in [1, 16]; default: 1
inference_threads: 1
