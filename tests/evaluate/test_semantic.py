import numpy as np

from bodyformer.evaluate.semantic import NONE, GestureClassifier, Segment


def gesture_clip(rng: np.random.Generator, kind: str, rest: int = 10, stroke: int = 20) -> np.ndarray:
    """[rest + stroke + rest, 3, 3]: a body that holds still, then one hand raises or sweeps."""
    positions = np.tile(np.array([[0.0, 100.0, 0.0], [20.0, 120.0, 0.0], [-20.0, 120.0, 0.0]]),
                        (2 * rest + stroke, 1, 1)) + rng.normal(scale=0.05, size=(2 * rest + stroke, 3, 3))
    arc = np.sin(np.linspace(0.0, np.pi, stroke)) * rng.uniform(20.0, 30.0)
    if kind == "raise":
        positions[rest:rest + stroke, 1, 1] += arc  # right hand up
    else:
        positions[rest:rest + stroke, 2, 0] -= arc  # left hand out to the side
    return positions


def segments(rng, count):
    out = []
    for i in range(count):
        kind = ("raise", "sweep")[i % 2]
        clip = gesture_clip(rng, kind)
        out.append(Segment(clip, 10, 30, kind))
        out.append(Segment(clip, 0, 10, NONE))
    return out


def test_classifier_separates_two_synthetic_gesture_classes():
    rng = np.random.default_rng(0)
    classifier = GestureClassifier.fit(segments(rng, 20))
    test = [s for s in segments(rng, 10) if s.label != NONE]
    predicted = [classifier.classify(s.positions, s.start) for s in test]
    assert predicted == [s.label for s in test]
    assert classifier.opening_frames == 20  # the strokes' length: shorter than STROKE_OPENING_FRAMES


def test_detect_finds_the_onset_and_the_class_and_nothing_in_still_motion():
    rng = np.random.default_rng(1)
    classifier = GestureClassifier.fit(segments(rng, 20))
    clip = gesture_clip(rng, "sweep")
    detection = classifier.detect(clip, 0, clip.shape[0])
    assert detection.label == "sweep"
    assert abs(detection.onset - 10) <= 3
    still = np.repeat(clip[:1], clip.shape[0], axis=0)
    assert classifier.detect(still, 0, still.shape[0]).onset is None
