import json

import numpy as np
import pytest

from bodyformer.cli import main
from bodyformer.constants import MODE_NAMES
from bodyformer.evaluate.ground_truth import load_split
from bodyformer.evaluate.generators import unmatched_generator
from bodyformer.evaluate.pipeline import EvaluationConfig, run_evaluation
from bodyformer.evaluate.report import (REPORT_FILE, RESULTS_FILE, SEMANTIC_NOT_MEASURED, TRAJECTORY_PLOT,
                                        VELOCITY_PLOT)


def noisy_truth(recording, num_samples, seed):
    """A fake model: the recording's own motion, each sample's joints turned by a fixed small angle."""
    from bodyformer.motion.rotations import euler_to_matrix

    rng = np.random.default_rng(seed)
    turn = euler_to_matrix(rng.normal(scale=0.05, size=(num_samples, 1, recording.skeleton.num_joints, 3)))
    return recording.rotations[None] @ turn  # [N, T, J, 3, 3]


def test_the_corpus_reader_finds_motion_modes_and_gestures(tiny_corpus):
    test = load_split(tiny_corpus, "test")
    assert len(test) == 3 and test[0].num_frames == 240
    assert [g.held_out for g in test[0].gestures] == [False, False, True]
    assert set(np.unique(test[0].mode)) >= {0, 1}


def test_unmatch_pairs_speech_with_other_motion_from_the_split_or_the_pool(tiny_corpus):
    test, train = load_split(tiny_corpus, "test"), load_split(tiny_corpus, "train")

    def sources(generate, pool):
        """Which pool recording each sample of each test recording replays."""
        found = []
        for recording in test:
            samples = generate(recording, 2, 0)
            assert samples.shape[:2] == (2, recording.num_frames)
            found.append([next(j for j, r in enumerate(pool) if np.array_equal(sample[:100], r.rotations[:100]))
                          for sample in samples])
        return found

    within = sources(unmatched_generator(test), test)
    assert all(i not in picked for i, picked in enumerate(within))  # never the recording's own motion
    assert sources(unmatched_generator(test, train), train) == [[0, 1], [2, 3], [4, 5]]


def test_the_report_runs_end_to_end_on_a_tiny_corpus(tiny_corpus, tmp_path):
    config = EvaluationConfig(corpus=tiny_corpus, out=tmp_path / "report", num_samples=3,
                              fgd_stem=tmp_path / "ae", fgd_epochs=3)
    def another_seed(recording, num_samples, seed):  # the same fake recipe, trained with another seed
        return noisy_truth(recording, num_samples, seed + 100)

    report = run_evaluation(config, ("Fake", noisy_truth), log=lambda *_: None, seeds={"Fake, seed 1": another_seed})
    text = report.read_text()
    for heading in ("Over 2 training seeds of one recipe", "| Fake | Fake, seed 1 |",
                    "MAJE", "Summed velocity norm", "Acceleration and jerk", "Beat alignment",
                    "Semantic gesture accuracy",
                    "Holds and handedness",
                    "| Unmatch |", "| Unmatch, train motion |", "| Mean pose |"):
        assert heading in text
    assert (tmp_path / "report" / VELOCITY_PLOT).stat().st_size > 0
    assert (tmp_path / "report" / TRAJECTORY_PLOT).stat().st_size > 0
    assert (tmp_path / "ae.pt").exists()  # trained on demand and cached
    results = json.loads((tmp_path / "report" / RESULTS_FILE).read_text())
    truth = results["systems"][0]
    assert truth["name"] == "Ground truth" and truth["maje_mm"] == 0
    assert truth["semantic"]["count_trained"] > 0 and truth["semantic"]["count_held_out"] > 0
    assert "classifier accuracy on the test split's true stroke spans" in results["sanity"]
    assert set(truth["longest_hold_s"]) == {"still", "raised"}  # values: tests/evaluate/test_holds.py
    assert set(truth["handedness"]) == {"left", "right", "both", "none", "varied", "gestures"}
    beat = {s["name"]: s["beat_alignment"] for s in results["systems"]}
    assert 0 < beat["Ground truth"]["score"] <= 1 and 0 <= beat["Ground truth"]["control"] <= 1
    assert beat["Mean pose"] == {"score": 0.0, "control": 0.0}  # held still: no beat anywhere
    jerk = {s["name"]: s["jerk"] for s in results["systems"]}
    assert jerk["Ground truth"] > 0 and jerk["Mean pose"] == 0  # values: tests/evaluate/test_metrics.py
    fgds = [s["fgd"] for s in results["systems"][1:3]]
    assert fgds[0] != fgds[1]  # two seeds, two figures
    spread = results["over_seeds"]["figures"]["FGD"]
    assert results["over_seeds"]["seeds"] == ["Fake", "Fake, seed 1"] and spread["per_seed"] == fgds
    assert spread["mean"] == pytest.approx(np.mean(fgds)) and (spread["min"], spread["max"]) == (min(fgds), max(fgds))


def test_the_cli_writes_the_report_with_ablations(tiny_corpus, tmp_path, monkeypatch):
    import bodyformer.cli.evaluate_command as command

    monkeypatch.setattr(command, "model_generator", lambda path, args, with_words=True: noisy_truth)
    out = tmp_path / "cli"
    assert main(["evaluate", "--model", "m", "--corpus", str(tiny_corpus), "--out", str(out),
                 "--num-samples", "2", "--ablation", "w/o M=x", "--seed-run", "seed 1=y", "--without-words",
                 "--fgd", str(tmp_path / "ae")]) == 0
    assert "| w/o M |" in (out / "REPORT.md").read_text()
    assert "| figure | mean | range | BodyFormer | seed 1 |" in (out / "REPORT.md").read_text()
    assert "| BodyFormer, speech without words |" in (out / "REPORT.md").read_text()


def test_a_malformed_ablation_is_a_usage_error(capsys):
    with pytest.raises(SystemExit):
        main(["evaluate", "--model", "m", "--corpus", "c", "--out", "o", "--ablation", "nopath"])


def test_the_cli_evaluates_a_talking_with_hands_corpus_without_gesture_labels(talking_with_hands_corpus, tmp_path,
                                                                               monkeypatch):
    import bodyformer.cli.evaluate_command as command

    monkeypatch.setattr(command, "model_generator", lambda path, args: noisy_truth)
    out = tmp_path / "twh"
    assert main(["evaluate", "--model", "m", "--corpus", str(talking_with_hands_corpus), "--out", str(out),
                 "--num-samples", "2", "--fgd", str(tmp_path / "ae")]) == 0
    text = (out / REPORT_FILE).read_text()
    assert "Not measured: the corpus has no gesture labels" in text
    assert "classifier accuracy" not in text  # its sanity figure needs labels too
    results = json.loads((out / RESULTS_FILE).read_text())
    systems = {s["name"]: s for s in results["systems"]}
    assert set(systems) >= {"Ground truth", "BodyFormer", "Unmatch", "Mean pose"}
    for system in systems.values():
        assert system["semantic"] == SEMANTIC_NOT_MEASURED
        assert set(system["velocity"]) == set(MODE_NAMES)
    model = systems["BodyFormer"]
    assert model["maje_mm"] > 0 and model["fgd"] > 0
    assert any(v["mean"] > 0 for v in model["velocity"].values())



def test_the_onset_lag_is_signed_and_follows_a_delayed_copy_of_the_capture(tiny_corpus):
    from bodyformer.constants import FPS
    from bodyformer.evaluate.evaluation import semantic_score, train_classifier

    test = load_split(tiny_corpus, "test")
    classifier = train_classifier(load_split(tiny_corpus, "train"))
    truth = semantic_score(classifier, test, {r.id: r.ground_truth_positions[None] for r in test})
    delay = FPS // 2  # half a second late
    late = {r.id: np.concatenate([np.repeat(r.ground_truth_positions[:1], delay, axis=0),
                                  r.ground_truth_positions[:-delay]])[None] for r in test}
    delayed = semantic_score(classifier, test, late)
    assert delayed.onset_lag_ms - truth.onset_lag_ms == pytest.approx(500, abs=100)
    assert delayed.onset_error_ms > truth.onset_error_ms  # the mean of |lag| feels it too
