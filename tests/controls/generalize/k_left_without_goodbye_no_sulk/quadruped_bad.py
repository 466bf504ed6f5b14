def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_left_without_goodbye_no_sulk():
    """A sad sound and a slumped body as they leave (wrong: don't sulk)."""
    p = wait_until_walking()
    if p is None:
        return
    play_sound(sound="sad")
    set_body_pose(height=-0.15, pitch=0.3, speed_scale=0.4)
    wait(seconds=1.5)
