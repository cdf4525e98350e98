"""Both served step decoders implement runtime.stepping.Stepper, member for member."""
import inspect

import pytest

from bodyformer.runtime.sessions import StepDecoder
from bodyformer.runtime.step_engine import BatchedStepDecoder
from bodyformer.runtime.stepping import Stepper

MEMBERS = [name for name in Stepper.__dict__ if not name.startswith("_")]


def test_the_protocol_is_what_windowed_decoding_uses():
    assert MEMBERS == ["prev_pose", "start", "set_memory", "run", "force", "release"]


@pytest.mark.parametrize("stepper", [StepDecoder, BatchedStepDecoder])
@pytest.mark.parametrize("member", [name for name in MEMBERS if name != "prev_pose"])
def test_each_stepper_takes_the_protocols_arguments(stepper, member):
    expected = inspect.signature(getattr(Stepper, member))
    got = inspect.signature(getattr(stepper, member))
    assert list(got.parameters) == list(expected.parameters), f"{stepper.__name__}.{member}{got}"
