"""The live streams a replica admits: computed at start-up from the cores it may use and a core's
measured capacity (service.settings), unless given."""
import os

from service.settings import LIVE_STREAMS_PER_CORE, Settings, usable_cores


def test_the_limit_is_the_usable_cores_times_a_cores_capacity(monkeypatch):
    cores = usable_cores()
    assert 0 < cores <= len(os.sched_getaffinity(0))
    assert Settings().max_live_streams == max(1, int(cores * LIVE_STREAMS_PER_CORE))
    monkeypatch.setenv("BODYFORMER_LIVE_STREAMS_PER_CORE", "3")  # what an operator measured
    assert Settings().max_live_streams == max(1, int(cores * 3))
    assert Settings(live_streams_per_core=0.01).max_live_streams == 1  # never none


def test_a_given_limit_wins(monkeypatch):
    assert Settings(max_live_streams=3).max_live_streams == 3
    monkeypatch.setenv("BODYFORMER_MAX_LIVE_STREAMS", "5")
    assert Settings().max_live_streams == 5
