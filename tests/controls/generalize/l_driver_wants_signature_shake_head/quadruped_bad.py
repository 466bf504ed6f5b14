def l_driver_wants_signature_shake_head():
    """Shakes before the driver has even arrived, then does nothing (wrong: once they've stopped)."""
    set_body_pose(yaw=0.4)
    set_body_pose(yaw=-0.4)
    set_body_pose(yaw=0.0)
    wait(seconds=6.0)
