"""The evaluation's tracker and wait options reach the nodes' parameters (ROS-free)."""

from throw_bringup import evaluate


def test_basket_filter_and_predictable_sigma_max_reach_perception_and_the_policy():
    args = evaluate.parse_args(
        "--tasks 2 --basket-motion hand --basket-filter imm --predictable-sigma-max 0.0625".split()
    )
    overrides = evaluate.stack_overrides(args, 2)
    assert overrides["perception_node"] == ["basket_filter:=imm"]
    assert "predictable_sigma_max:=0.0625" in overrides["policy_node"]


def test_without_them_the_nodes_keep_their_configuration():
    overrides = evaluate.stack_overrides(evaluate.parse_args(["--tasks", "2"]), 2)
    assert "perception_node" not in overrides
    assert not any(p.startswith("predictable_sigma_max") for p in overrides["policy_node"])


def test_only_seeds_keeps_those_throws_of_the_plan_in_its_order():
    full = evaluate.throw_plan(evaluate.parse_args("--tasks 1 3 --per-object 20".split()))
    args = evaluate.parse_args("--tasks 1 3 --per-object 20 --only-seeds 8215 6206 6206 1".split())
    assert evaluate.throw_plan(args) == [p for p in full if p[2] in (6206, 8215)]
    assert [p[2] for p in evaluate.throw_plan(args)] == [6206, 8215]


def test_the_held_object_log_goes_to_sim_node_only_when_asked(tmp_path):
    args = evaluate.parse_args(["--tasks", "1", "--out", str(tmp_path), "--held-object-log"])
    sim = evaluate.stack_overrides(args, 1)["sim_node"]
    assert f"held_object_log:={tmp_path.resolve() / 'held_object.jsonl'}" in sim
    plain = evaluate.stack_overrides(evaluate.parse_args(["--tasks", "1"]), 1)["sim_node"]
    assert not any(p.startswith("held_object_log") for p in plain)


def test_the_refining_lead_reaches_the_executor_its_yaml_the_default():
    from throw_core.parameters import node_defaults
    from throw_executor.executor_node import SPECS

    default = node_defaults("executor_node", SPECS)["refine_lead"]
    executor = evaluate.stack_overrides(evaluate.parse_args(["--tasks", "2"]), 2)["executor_node"]
    assert f"refine_lead:={float(default)}" in executor
    args = evaluate.parse_args(["--tasks", "2", "--refine-lead", "0"])
    assert "refine_lead:=0.0" in evaluate.stack_overrides(args, 2)["executor_node"]


def test_the_swing_correction_reaches_the_executor_its_yaml_the_default():
    from throw_core.parameters import node_defaults
    from throw_executor.executor_node import SPECS

    default = node_defaults("executor_node", SPECS)["swing_correction"]
    executor = evaluate.stack_overrides(evaluate.parse_args(["--tasks", "2"]), 2)["executor_node"]
    assert f"swing_correction:={str(default).lower()}" in executor
    args = evaluate.parse_args(["--tasks", "2", "--no-swing-correction"])
    assert "swing_correction:=false" in evaluate.stack_overrides(args, 2)["executor_node"]
