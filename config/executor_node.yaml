# Parameters of `ros2 run throw_executor executor_node --ros-args --params-file config/executor_node.yaml`.
executor_node:
  ros__parameters:
    use_sim_time: true            # every wait, the release and the trajectory stamps run on /clock
    # Which robot interfaces the executor speaks (read-only: fixed at start).
    #   ur:  only what a real UR5e + Robotiq cell offers: FollowJointTrajectory goals to
    #        /scaled_joint_trajectory_controller/follow_joint_trajectory, GripperCommand goals to
    #        /robotiq_gripper_controller/gripper_cmd (the release goal sent by this node at the
    #        moment, on its own thread), /speed_scaling_state_broadcaster/speed_scaling.
    #        sim_node and its gripper controller answer them as the drivers do, so what is tested
    #        here is what would drive a real cell.
    #   sim: this project's simulator topics: /arm/joint_trajectory and /gripper/command, whose
    #        stamp the sim's gripper acts on (only the sim offers a future-stamped gripper
    #        command); kept for comparison and for the runs recorded under it.
    # Measured end to end: the U-R column lands 94 / 85 / 90 under ur, release p95 5.0 ms
    # (results/stack_ur_gripper_process), 93 / 81 / 92 under sim (results/stack_cycle_soonest).
    hardware: ur
    # The finger joints of /joint_states: opening between the pads (m) = finger_opening_offset +
    # finger_opening_scale x the sum of their positions, and a GripperCommand goal's position (ur)
    # is that sum. The sim: two prismatic joints, half the opening each. A real 2F-140 under
    # ros2_robotiq_gripper publishes one revolute `finger_joint` (prefixed), 0 rad open (140 mm)
    # to 0.695 rad closed, and its GripperCommand position is that angle:
    # [finger_joint], offset 0.14, scale -0.2014 (-0.14 / 0.695; linear, as the driver's register).
    finger_joints: [left_finger_joint, right_finger_joint]
    finger_opening_offset: 0.0    # m
    finger_opening_scale: 1.0     # m per unit of the joints' positions
    # ur: what /speed_scaling_state_broadcaster/speed_scaling reads at full speed. ur_controllers'
    # docs say 0..1, but its published source (SpeedScalingStateBroadcaster::update) sends the
    # factor x 100, a percentage: 100.0 on a real UR. A throw is refused below this.
    speed_scaling_full: 100.0
    # ur: the release thread sleeps to this long before the open goal's moment, then spins on the
    # monotonic clock for the rest (a sleep wakes ~0.2 ms late). Short: on this shared 2-core
    # machine (load 2.9) a 5 ms spin was late by median 2-4 ms, p90 7.7 ms (the scheduler preempts
    # a thread that burned its share spinning); 1 ms: median 0.04, p90 0.06, max 1.6-4.3 ms.
    release_wake_early: 0.001     # s of wall time
    # ur: the release thread's priority. SCHED_FIFO (1-99) if permitted, else the nice value (a
    # warning is logged once); 0 / 0: the normal scheduler. See README "Hardware profiles".
    release_thread_priority: 50
    release_thread_nice: -10
    # ur: the sim-to-wall map's offset from the least delayed of the newest ticks (wall s), not
    # from the whole 2 s window: sim_node lags its real-time factor under load (up to 0.5 sim s)
    # and then races to catch up; the window's best tick mapped the release up to 180 ms early.
    clock_map_recent: 0.25
    # The lead time -- from the decision (the /plan_throw request, decide_before_ready before the
    # arm reaches the ready pose) to the kernel's start -- is config/throw.yaml's
    # stack.wind_up_time, shared with the policy node, which predicts the basket that far ahead.
    # The executor starts the kernel then -- or up to the answer's start_slack sooner, as soon as
    # this throw's shortest wind-up allows (a basket at rest) -- and the wind-up from the ready
    # pose to (pan, j_i) fills the time left after the arm arrived and the answer came.
    # The throw trajectory is stamped this far after the decision arrived, so that the controller
    # receives it before it starts (it starts on arrival when the stamp has passed) and the kernel
    # starts when planned. It covers this node's clock lagging the sim's (in the one-process test
    # on a loaded machine: median 4 ms, p95 25-35 ms, max 67-133 ms) and the transit.
    start_margin: 0.1             # s
    # Planning the throw must leave this share of start_margin, else it is planned again from a
    # later start (throw_plan_attempts times in all, then refused as too_fast).
    start_margin_reserve: 0.25
    throw_plan_attempts: 3
    trajectory_rate: 100.0        # Hz, samples of every trajectory (positions + velocities)
    # Every move but the kernel is the time-optimal straight line in joint space under these
    # limits: a trapezoid of speed shared by all joints (they start and stop together), the most
    # limited joint at its speed or acceleration limit; and is checked against them.
    # Of 180 deg/s (UR5e): 0.95, not 1: the sim's position control saturates at the limit, so a
    # move planned at it could not make up the lag it builds while accelerating.
    speed_fraction: 0.95
    # of 180 deg/s: the wind-up, whose duration the lead time fixes: a trapezoid of speed, the
    # gentlest acceleration under this speed. At stack.wind_up_time 1.15 s and start_margin 0.1 s
    # the widest wind-up (85 deg of shoulder, ready -90 -> j_i -175) fits up to 0.1 s of decision
    # latency within the shoulder's 7 rad/s^2 (measured 10-20 ms of sim time).
    windup_speed_fraction: 0.95
    # rad/s^2 per joint (pan, shoulder, elbow, wrist 1-3). UR publishes none (URScript's default
    # a=1.4 is a program default, not the arm's limit). Each is the acceleration the joint reaches
    # within 80% of its effort limit (robot.yaml) after gravity, at its worst posture (arm
    # straight out, the kernel's shoulder range) with the heaviest object the sim draws (0.72 kg),
    # capped at the 18.9 rad/s^2 the kernel itself already asks of the shoulder (tau 0.5 s):
    # results/stack_fast_cycle/acceleration_budget.py. The shoulder, lifting the whole arm, is
    # the one held low (7).
    acceleration_limit: [18.0, 7.0, 18.0, 18.0, 18.0, 18.0]
    # s: the shortest move. A time-optimal 15 cm descent takes ~0.3 s; this only keeps a tiny
    # move's first sample (at 0.1 s) from being its last.
    min_move_duration: 0.2
    # The lift and the move from the pre-grasp to the ready pose as one trajectory: the move
    # starts while the lift still runs (at half of it when every check passes then, else later),
    # so the arm does not stop and settle at the pre-grasp. The weighing window still runs from the
    # grasp to the arrival at the ready pose.
    blend_lift: true
    # wall s: a pick planned in longer than this (a scene near the obstacle, where the IK fails on
    # several grasp candidates, took 2-6 s) waits for a clock tick from after it before its first
    # move: this node's clock stood while it planned, and the approach went out with a start
    # seconds old, its arrival deadline passing while the arm had hardly begun (motion_failed,
    # results/grasp_in_hand/README.md). An ordinary pick plans in 0.01-0.3 s: no wait.
    fresh_clock_after: 0.5
    # The grasp also on the wrist-flipped branch (wrist 2 at +90 deg, as in the throwing posture):
    # the fastest of both branches' solutions; false: only the elbow-up, wrist-down branch.
    flipped_wrist_grasp: true
    # The close stamped to act when the descent is planned to end (its lead runs during the
    # descent); false: stamped once the descent has arrived.
    close_during_descent: true
    pregrasp_height: 0.15         # m above the grasp pose: approach from there, lift to there
    # When the obstacle blocks the joint-space move to the pre-grasp or from it to the ready pose
    # (Task 3 with the basket near and on the pick side: 5% of layouts), the move goes through a
    # pose this high over the object instead (the obstacle is 0.22 m tall).
    transit_height: 0.5           # m, TCP
    table_clearance: 0.02         # m: wrist points, TCP and held object above the table top
    obstacle_margin: 0.05         # m between the obstacle box and the arm (link radius added)
    # m: an object whose perceived footprint's sides differ by at most this (a can, a ball, a
    # cube: perception's box of a ball is up to ~2 cm short on its hidden side) is also grasped
    # with the fingers opening along the obstacle's faces when perception's grasp is blocked: the
    # hand is a flat box (7 x 16 cm), and turned so, its thin side faces the obstacle. Each of
    # the fast-cycle column's 4 Task 3 pick refusals had an object 16-20 cm from the obstacle;
    # 3 of them (cans) are picked so. 0: perception's grasp only.
    aligned_grasp_tolerance: 0.015
    gripper_open: 0.14            # m between the pads (2F-140 stroke)
    gripper_effort: 100.0         # N
    # The grasp is checked once the fingers, having moved, stood still for grasp_still_time (the
    # pads on the object, or shut on nothing): the sim holds the object from the step both pads
    # touch it, and its fingers then stop. 0.05 s is 6 joint states at 120 Hz; a closing finger
    # changes the opening by 2.5 mm each. grasp_settle bounds the wait after the close acts (the
    # 2F-140's full stroke at 0.15 m/s per finger is 0.47 s).
    grasp_still_time: 0.05        # s
    grasp_settle: 0.8             # s of sim time after the close acts: the longest the check waits
    min_grasp_opening: 0.01       # m: pads closer than this after closing = nothing was grasped
    max_graspable_width: 0.13     # m: an object wider than this (short side) is not picked
    reach_radius: 0.85            # m from the base axis: objects beyond it are not picked
    # (the world model age limit is config/throw.yaml stack.world_model_max_age, the policy's too)
    position_tolerance: 0.03      # rad: a move is done when every joint is this close to its end
    settled_speed: 0.05           # rad/s ... and slower than this (the sim's position control
                                  # leaves up to 0.012 rad of steady-state error: measured)
    motion_timeout: 2.0           # s of sim time after a move's planned end before it counts as failed
    # Every wait also has a wall-clock limit, base + per_sim_s x its sim duration: the sim clock
    # stopped (a dead sim) ends the goal instead of hanging it.
    wall_timeout_base: 30.0       # s
    wall_timeout_per_sim_s: 10.0  # wall s per sim s
    stop_time: 0.2                # s: a cancelled goal brings the arm to rest this fast
    service_timeout: 10.0         # s of wall time for /world_model and /plan_throw
    # A refusal the next camera frame may lift (basket_not_tracked: the basket missed in one frame;
    # stale_world_model) is asked again; each retry is a new decision, with its own lead time.
    # A restarted perception_node takes DDS discovery (over 1.3 s seen in CI) to reach the policy.
    # Counted over consecutive transient refusals: another refusal between starts it again.
    transient_wait: 3.0           # s of sim time
    # s before the move to the ready pose is planned to end: the decision is asked then (and no
    # sooner than min_weighing_time into the F/T window, which it ends), so that the answer is
    # there when the arm arrives. The lead time still runs from the request, so the wind-up gets
    # wind_up_time - this - the settle: 0.85 s, enough for 93 % of the fast-cycle column's
    # wind-ups (the shoulder's 70 deg at 7 rad/s^2); a wider one is decided again at the ready
    # pose with the whole lead. Saves this on every other throw. 0: decided at the ready pose.
    decide_before_ready: 0.2      # s of sim time
    # A moving basket (the answer's start_slack under the whole lead): the first decision only
    # sets the throw's start pose (pan, j_i); the arm moves there (time-optimal) and the policy
    # is asked again, refine_ask_ahead before it arrives, with refine_lead: s from that request
    # to the kernel's start, covering refine_ask_ahead, start_margin and a correction wind-up of
    # the rest (0.25 s), planned as soon as the arm is at the start pose (not after the
    # controller's result). The request says where the arm will be and how far that wind-up
    # reaches (PlanThrow start_shoulder, start_reach: 6 deg of shoulder at 7 rad/s^2), so that
    # a selecting policy keeps to the throws that fit. The basket is predicted over refine_lead + release + flight (~1.3 s)
    # instead of ~2.3 s. A correction too wide for it moves the arm to the new start and asks
    # again, refine_attempts in all. 0: off (one decision, the whole lead). results/refine.
    refine_lead: 0.4              # s
    refine_ask_ahead: 0.05        # s of sim time
    refine_attempts: 3
    # A moving basket looked at again during the swing: swing_look_ahead before the turn begins
    # (throw.yaml swing_correction: 0.25 s before the release) the executor asks the world model
    # and replaces the playing throw with one whose pan turns onto the basket seen then, ending at
    # rest at the release (a FollowJointTrajectory goal stamped as the first: joined mid-swing);
    # the release, and the open command stamped for it, move to keep the decision's range.
    # Task 2, hand basket, the env: 57 -> 77 of 100 with the pan alone (results/refine/swing).
    swing_correction: true
    swing_look_ahead: 0.06        # s of sim time
    # A flat object is picked by the top of its sides (the fingertips kept off the table), its
    # centre farther out along the arm than the training world holds it (the soap: 25 mm, a 2 %
    # faster release for the same parameters); the release moves to land its centre where the
    # training seat's would. Task 2 unseen, the env holding objects as the executor does: 93.6
    # -> 95.8 % (soap 80 -> 89); through the stack, and in the env under the stack's draws, no
    # gain is shown (results/seat).
    seat_compensation: true
    # A throw goal the controller rejects before the arm moves (it came after its stamp and the arm
    # could not catch up from where it stood: 3 of 200 in results/stack_ur_task13_select_seat) is
    # thrown again from the ready pose with a fresh decision, the object kept in the hand.
    throw_rejected_retries: 1
    # The ur profile times the release itself: the open is withheld when, at its send, the arm still
    # stands within this of the throw's start, slower than settled_speed (its goal rejected, the
    # answer late): the object is not dropped from the ready pose. Position alone does not do: the
    # kernel swings back up through the ready pose, and released a peach 4.3 mrad from it
    # (results/stack_ur_task13_select_rest, 8210). (sim profile: stamped opens, never withheld.)
    release_guard_travel: 0.005   # rad
    decision_retries: 5           # times an answer that left too little of the lead time for the wind-up is asked again
    decision_retry_wait: 0.1      # s of sim time between the tries
    # A moving basket predicted outside the throwing envelope (near the end of its path, before it
    # turns back) is asked about again, every decision_retry_wait, for this long.
    envelope_wait: 3.0            # s of sim time
    # A basket whose predicted position at the landing is too uncertain (policy_node
    # predictable_sigma_max: it is turning, stopping or starting) is asked about again, every
    # decision_retry_wait, for this long; then the throw is refused with unpredictable_basket.
    # basket_motion.yaml hand: manoeuvres last 0.25-2 s and dwells 0.3-2 s, cruises 0.6-3 s.
    # policy_node basket_wait refuses with the same code while it waits, up to its own bound
    # (config/basket_wait.yaml rule.wait_max, 6 s), then throws: this is longer.
    predictable_wait: 7.0         # s of sim time
    # The release is stamped by the gripper latency measured at the grasp (the fingers' motion after
    # the close, stamped gripper_command_lead ahead), so the fingers open when the policy planned for
    # whatever this gripper's latency; off: by the latency the policy was trained with (20 ms).
    gripper_latency_calibration: true
    # s: more than this node's clock may lag the sim's (62 ms seen under load). The close is
    # stamped to act when the descent is planned to end, at least this far ahead: the lead runs
    # during the descent (~0.3 s), not after it.
    gripper_command_lead: 0.2
    # ur: the close goes out at least this long (wall s) after it is scheduled: a stale clock made
    # newest + gripper_command_lead already past (-0.6 and -30 ms "already past" under load)
    gripper_send_min_lead: 0.05
    max_gripper_latency: 0.2      # s: a measurement above this is not trusted
    # The held mass (sent to the policy for an object-aware model) is the wrist F/T force integrated
    # over the lift and the moves to the ready pose, less the TCP's velocity change (wrench.py;
    # ~1-3 s: 120-360 samples at sim_node's 120 Hz). Fewer samples than this and it is sent as not
    # measured: 3.5 N of noise per sample is ~0.036 kg of mass error at 100 (the training env
    # models 240: 0.023 kg).
    min_wrench_samples: 100
    # s: the window (grasp -> arrival at the ready pose) lasts at least this long, the move that
    # ends it slowed to fit: min_wrench_samples at sim_node's 120 Hz take 0.83 s; 1.0 s gives 120
    # (the fast moves alone would leave a kept object's move to the ready pose at ~0.7 s).
    min_weighing_time: 1.0
    # s: when the window's samples were still too few (a busy host lost them: 3 of 100 throws
    # of a loaded run), the object is weighed again standing at the ready pose this long (120
    # samples at sim_node's 120 Hz, 500 at a UR's), not sent unmeasured; 0: not weighed again.
    rest_weighing_time: 1.0
