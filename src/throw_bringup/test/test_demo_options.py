"""The demo's basket options reach the nodes' parameters (ROS-free)."""

import pytest

from throw_bringup import demo


def test_the_demo_s_default_basket_turns_and_the_policy_waits_for_it():
    overrides = demo.stack_overrides(demo.parse_args(["--task", "2"]))
    assert "basket_motion:=back_and_forth" in overrides["sim_node"]
    assert "basket_wait:=true" in overrides["policy_node"]
    # the model trained on baskets that turn; the YAML's for a basket that does not, or --algo
    assert "algo:=sac_motion" in overrides["policy_node"]
    straight_args = demo.parse_args(["--task", "2", "--basket-motion", "straight"])
    straight = demo.stack_overrides(straight_args)
    assert not any(a.startswith("algo:=") for a in straight["policy_node"])
    task3 = demo.stack_overrides(demo.parse_args(["--task", "3"]))
    assert not any(a.startswith("algo:=") for a in task3["policy_node"])
    chosen = demo.stack_overrides(demo.parse_args(["--task", "2", "--algo", "sac_robust"]))
    assert "algo:=sac_robust" in chosen["policy_node"]
    assert "algo:=sac_motion" not in chosen["policy_node"]


@pytest.mark.parametrize(
    "argv, motion, wait",
    [
        (["--basket-motion", "hand"], "hand", True),
        (["--basket-motion", "hand", "--no-basket-wait"], "hand", False),
        (["--basket-motion", "straight"], "on_trigger", False),  # as in training: no wait
    ],
)
def test_the_basket_motion_and_the_wait_reach_sim_node_and_the_policy(argv, motion, wait):
    overrides = demo.stack_overrides(demo.parse_args(argv))
    assert f"basket_motion:={motion}" in overrides["sim_node"]
    assert ("basket_wait:=true" in overrides["policy_node"]) == wait


def test_an_unknown_basket_motion_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as caught:
        demo.parse_args(["--basket-motion", "circle"])
    assert caught.value.code == 2 and "circle" in capsys.readouterr().err
