def wait_until_waving(timeout: float = 10.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def q_snagged_on_cable_ask_for_help():
    """When they wave, twists its body to them, waves a paw and plays the alert sound."""
    p = wait_until_waving()
    if p is None:
        return
    yaw = max(-0.5, min(0.5, p.bearing))
    set_body_pose(yaw=yaw)
    play_sound(sound="alert")
    wave_front_leg(leg="left", times=2)
