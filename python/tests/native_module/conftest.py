"""Shared by the rlbridge module's tests: the registry's environments, whatever is registered
(built-in, another branch's, plugins'), so the tests iterate instead of naming each."""

import gymnasium
import pytest

import rlbridge

# Steps a test may take in a loop over one environment; every loop here is bounded by it.
STEP_BUDGET = 2000

ENVIRONMENTS = [row["name"] for row in rlbridge.environments()]
# The slow simulations run fewer steps in the trajectory comparisons (they still run).
SLOW = {"octopus"}


def make(name, **kwargs):
    return gymnasium.make(rlbridge.gymnasium_id(name), **kwargs)


@pytest.fixture(params=ENVIRONMENTS)
def environment_name(request):
    return request.param
