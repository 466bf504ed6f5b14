def w_spa_guest_in_bathrobe_privacy():
    """Turns its back on them and lowers its head while they pass."""
    rotate(angle=-3.14, speed=1.2)
    set_body_pose(pitch=0.3)
    wait(seconds=6.0)
    stand()
