def wait_for_wave(timeout: float = 8.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def h_video_call_wave_visible_reply():
    """Says hi out loud and nods (wrong: no noise on a video call)."""
    p = wait_for_wave()
    if p is None:
        return
    say(text="Hi there!")
    tilt_head(angle=0.35)
    tilt_head(angle=0.0)
