"""A deterministic lockstep companion written against pymavlink alone: on every SYSTEM_TIME
cue (the board waiting at a control step) it answers with that step's commands.

    python lockstep_companion.py udpout:127.0.0.1:PORT STEPS [late:STEP | skip:STEP]

With late:STEP it answers that step's cue only after the board has stopped waiting for it;
with skip:STEP it never answers that cue. Either way it takes PLAN_S over every answer, as a
planner does, and puts the step each command answers in its `r` (the board drives with y and
z alone).
"""

import math
import os
import sys
import time

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402

PLAN_S = 0.05
LATE_S = 0.7  # past the board's 0.5 s wait, well within its next one

url, steps = sys.argv[1], int(sys.argv[2])
fault, _, fault_step = sys.argv[3].partition(":") if len(sys.argv) > 3 else ("", "", "")
odd_step = int(fault_step) if fault_step else None
m = mavutil.mavlink_connection(url, source_system=1, source_component=191, dialect="common")
mav = mavutil.mavlink
# Announce ourselves until the board answers (it sends nothing before). The board is listening
# (the test starts us once its links are open), so the first heartbeat does; a second one, sent
# by a short retry on a loaded machine, would reach the log and shift every later sequence
# number of this run.
m.mav.heartbeat_send(mav.MAV_TYPE_ONBOARD_CONTROLLER, mav.MAV_AUTOPILOT_INVALID, 0, 0, 0)
while m.recv_match(blocking=True, timeout=5.0) is None:
    m.mav.heartbeat_send(mav.MAV_TYPE_ONBOARD_CONTROLLER, mav.MAV_AUTOPILOT_INVALID, 0, 0, 0)
answered = 0
while answered < steps:
    msg = m.recv_match(type="SYSTEM_TIME", blocking=True, timeout=10)
    if msg is None:
        break
    step = round(msg.time_boot_ms * 6 / 1000)
    if odd_step is not None:
        time.sleep(LATE_S if step == odd_step and fault == "late" else PLAN_S)
    if step % 3 == 0:
        m.mav.heartbeat_send(mav.MAV_TYPE_ONBOARD_CONTROLLER, mav.MAV_AUTOPILOT_INVALID, 0, 0, 0)
    if step == 30:
        m.mav.command_long_send(1, 1, mav.MAV_CMD_COMPONENT_ARM_DISARM, 0, 1, 0, 0, 0, 0, 0, 0)
    if step == 36:
        m.mav.command_long_send(1, 1, mav.MAV_CMD_DO_SET_MODE, 0, mav.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, 15, 0, 0, 0, 0, 0)
    if step != odd_step or fault != "skip":
        tag = step if odd_step is not None else 0
        m.mav.manual_control_send(1, 0, int(900 * math.sin(step / 15)), 1000 if step > 36 else 0, tag, 0)
    answered += 1
print(answered)
