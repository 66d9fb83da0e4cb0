"""throw_core: the facts every throw-basket package shares, ROS-free and simulator-free.

Modules: kernel (the throwing kernel), kinematics (UR5e DH FK/IK/Jacobian), state (the paper's
19-D state), analytic (the ballistic thrower), config (finding, loading and validating the YAML),
reasons (failure codes), ros_time (seconds <-> builtin_interfaces, imported lazily), objects
(catalog extents and the grasp point), arm_model (the arm's cylinders, gripper and point chain),
limits (the one joint-trajectory limits check), envelope (the throwing envelope), ballistic
(the kernel's release and its ballistic landing).
Importing any of them imports numpy, scipy and PyYAML only (test_core_imports.py).
"""
