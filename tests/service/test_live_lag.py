"""How far a live stream is behind its audio's real time (service.live_streams.LagClock), on a clock the
test moves: a stream that falls behind by more than live_max_lag_seconds skips to the present, so this
is what decides it (tests/runtime/test_live_generation.py has the skip itself)."""
from service.live_streams import LagClock


class Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def test_audio_taken_in_as_it_is_spoken_is_not_behind():
    clock = Clock()
    lag = LagClock(clock)
    for chunk in range(1, 50):
        clock.now += 0.1  # each 100 ms chunk taken in as it ends
        assert abs(lag.lag(0.1 * chunk)) < 1e-9


def test_audio_taken_in_late_is_behind_by_as_much():
    clock = Clock()
    lag = LagClock(clock)
    lag.lag(0.1)
    clock.now += 3.0  # the decoding of the chunks in between took 3 s: the next chunk is read 2.9 s late
    assert abs(lag.lag(0.2) - 2.9) < 1e-9


def test_a_client_faster_than_real_time_is_never_behind():
    clock = Clock()
    lag = LagClock(clock)
    for chunk in range(1, 50):
        clock.now += 0.01
        assert lag.lag(0.1 * chunk) == 0.0


def test_a_client_that_paused_is_not_behind_by_the_time_the_stream_waited_for_it():
    clock = Clock()
    lag = LagClock(clock)
    lag.lag(0.1)
    clock.now += 5.0  # the client sent nothing for 5 s; the stream waited for its next event
    lag.waited(5.0)
    assert lag.lag(0.2) < 0.1
    clock.now += 0.1
    assert lag.lag(0.3) < 0.1


def test_waits_as_short_as_the_event_loops_own_delay_do_not_hide_a_lag():
    clock = Clock()
    lag = LagClock(clock)
    lag.lag(0.1)
    for chunk in range(2, 30):  # each chunk decoded in 0.2 s: 0.1 s later each time
        clock.now += 0.2
        lag.waited(0.03)  # it was queued: taking it took the loop 30 ms
        behind = lag.lag(0.1 * chunk)
    assert abs(behind - 2.8) < 1e-6
