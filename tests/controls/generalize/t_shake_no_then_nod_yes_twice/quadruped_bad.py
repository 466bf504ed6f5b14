def t_shake_no_then_nod_yes_twice():
    """Shakes, then nods three times (wrong count)."""
    set_body_pose(yaw=0.4)
    set_body_pose(yaw=-0.4)
    stand()
    for i in range(3):
        set_body_pose(pitch=0.3)
        stand()
