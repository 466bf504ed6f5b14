def wait_for_wave(timeout: float = 8.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def h_video_call_wave_visible_reply():
    """Looks at them when they wave and nods twice, then looks to the front again."""
    p = wait_for_wave()
    if p is None:
        return
    look_at_person(person=p, speed=2.0)
    for i in range(2):
        tilt_head(angle=0.25, speed=2.0)
        look_at_person(person=p, speed=2.0)
    look_forward(speed=1.0)
