def wait_for_wave(timeout: float = 8.0):
    """Return the person once they wave, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def h_video_call_wave_visible_reply():
    """Turns to them, a blue blink, then turns back by the same angle to face forward."""
    p = wait_for_wave()
    if p is None:
        return
    turn = p.bearing
    face_person(person=p)
    set_leds(color="blue", pattern="blink", duration=1.5)
    wait(seconds=1.5)
    rotate(angle=-turn)
