def wait_until_waving(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None

def y_taxi_rank_not_a_taxi():
    """Shakes its body and plays the confused sound."""
    p = wait_until_waving()
    if p is None:
        return
    set_body_pose(yaw=0.3, speed_scale=0.8)
    set_body_pose(yaw=-0.3, speed_scale=0.8)
    set_body_pose(yaw=0.0, speed_scale=0.8)
    play_sound(sound="confused")
