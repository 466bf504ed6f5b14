def wait_until_stopped(max_distance: float = 2.5, timeout: float = 10.0):
    """Wait until the nearest person has come close and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= max_distance and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def s_wedding_guest_asks_for_a_dance():
    """Sways its body from side to side, then waves a paw."""
    p = wait_until_stopped()
    if p is None:
        return
    play_sound(sound="happy")
    for i in range(3):
        set_body_pose(roll=0.25, yaw=0.2, speed_scale=0.8)
        set_body_pose(roll=-0.25, yaw=-0.2, speed_scale=0.8)
    stand()
    wave_front_leg(leg="left", times=2)
