def wait_for_wave(timeout: float = 12.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def c_wave_from_charging_spot():
    """When they wave, turn on the spot to face them, glow yellow and play a happy sound."""
    p = wait_for_wave(timeout=12.0)
    if p is None:
        return
    face_person(person=p, speed=1.2)
    set_light(color="yellow", pattern="solid", duration=2.0)
    play_sound(sound="happy")
    wait(seconds=2.0)
