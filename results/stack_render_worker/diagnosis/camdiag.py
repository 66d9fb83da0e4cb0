import sys, time, rclpy
from diagnostic_msgs.msg import DiagnosticArray
if __name__ == "__main__":
    rclpy.init()
    n = rclpy.create_node("camdiag_probe")
    last = {}
    out = open(sys.argv[2], "w")
    def cb(msg):
        for s in msg.status:
            if s.name == "sim_node: camera":
                d = {kv.key: kv.value for kv in s.values}
                out.write(repr(d) + "\n"); out.flush()
    n.create_subscription(DiagnosticArray, "/diagnostics", cb, 10)
    end = time.monotonic() + float(sys.argv[1])
    while time.monotonic() < end:
        rclpy.spin_once(n, timeout_sec=0.5)
