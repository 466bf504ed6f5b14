def wait_for_wave(timeout: float = 10.0):
    """Return the person once they are waving, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def k_wave_from_far_go_over():
    """A chime and green glow, then a walk part of the way and a stop as they leave."""
    p = wait_for_wave()
    if p is None:
        return
    play_sound(sound="chime")
    set_leds(color="green", duration=2.0)
    face_person(person=p)
    walk(distance=1.2, speed=0.5)
    wait(seconds=1.0)
