from protocol import generate
from protocol.dialect import mavlink


def test_committed_dialect_module_matches_its_xml():
    assert generate.MODULE_PATH.read_text() == generate.generate_source(), "run: python -m protocol.generate"


def test_truth_message_round_trip():
    tx = mavlink.MAVLink(None, 1, 1)
    msg = mavlink.MAVLink_offroad_truth_message(123456, 1.5, -2.25, 0.5, 2.0, 0.1, 6.0, 99.0, 3, 2, mavlink.OFFROAD_TRUTH_IN_TALL_GRASS)
    buf = msg.pack(tx)
    out = mavlink.MAVLink(None, 2, 1).decode(bytearray(buf))
    assert out.get_type() == "OFFROAD_TRUTH"
    assert (out.time_usec, out.terrain_class, out.reset_count) == (123456, 2, 3)
    assert abs(out.y + 2.25) < 1e-6 and out.flags == mavlink.OFFROAD_TRUTH_IN_TALL_GRASS


def test_board_messages_are_common_xml():
    # Everything but the emulator's truth is a standard message: ids below 52500.
    for name in ("HEARTBEAT", "SYS_STATUS", "HIGHRES_IMU", "ATTITUDE", "LOCAL_POSITION_NED", "GLOBAL_POSITION_INT",
                 "GPS_RAW_INT", "RC_CHANNELS", "ESTIMATOR_STATUS", "STATUSTEXT", "MANUAL_CONTROL", "OBSTACLE_DISTANCE",
                 "GPS_RTCM_DATA", "COMMAND_LONG"):
        assert getattr(mavlink, f"MAVLINK_MSG_ID_{name}") < 52500
