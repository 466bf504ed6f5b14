def wait_for_wave(timeout: float = 8.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def h_video_call_wave_visible_reply():
    """Turns to them and waves a paw, but stays facing them (wrong: it was to face forward again)."""
    p = wait_for_wave()
    if p is None:
        return
    face_person(person=p)
    wave_front_leg(leg="right", times=2)
