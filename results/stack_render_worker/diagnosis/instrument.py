import sys
root = sys.argv[1]
p=root+'/src/throw_sim/throw_sim/sim_node.py'
s=open(p).read()
s=s.replace('''    def _tick(self):
        rtf = self._param("real_time_factor")''','''    def _tick(self):
        _t0 = time.monotonic()
        try:
            self._tick_inner()
        finally:
            _TLOG.append(("tick", _t0, time.monotonic() - _t0))

    def _tick_inner(self):
        rtf = self._param("real_time_factor")''',1)
s=s.replace('''PACE_SLACK = 0.1
''','''PACE_SLACK = 0.1
_TLOG = []  # TEMPORARY instrumentation


def _dump_tlog():
    import os
    path = os.environ.get("THROW_SIM_TIMING_LOG")
    if path:
        with open(path, "w") as f:
            json.dump(_TLOG, f)
''',1)
s=s.replace('''    finally:
        if node is not None:
            node.destroy_node()''','''    finally:
        _dump_tlog()
        if node is not None:
            node.destroy_node()''',1)
open(p,'w').write(s)
p=root+'/src/throw_sim/throw_sim/ur_driver.py'
s=open(p).read()
s=s.replace('''    def _gripper_goal_callback(self, goal) -> GoalResponse:
''','''    def _gripper_goal_callback(self, goal) -> GoalResponse:
        from . import sim_node as _sn
        import time as _time

        _sn._TLOG.append(("gripper_goal", _time.monotonic(), float(goal.command.position)))
''',1)
open(p,'w').write(s)
p=root+'/src/throw_executor/throw_executor/ur_robot.py'
s=open(p).read()
s=s.replace('''            f"{1e3 * (sent.woke - sent.deadline):+.2f} ms from it"
        )''','''            f"{1e3 * (sent.woke - sent.deadline):+.2f} ms from it; TLOG called {sent.called:.6f}"
        )''',1)
open(p,'w').write(s)
