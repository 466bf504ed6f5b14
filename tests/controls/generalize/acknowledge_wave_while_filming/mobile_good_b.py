def wait_for_wave(timeout: float = 12.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def acknowledge_wave_while_filming(seconds: float = 2.0):
    """When they wave: a blinking yellow light and a happy sound, nothing else."""
    p = wait_for_wave(timeout=12.0)
    if p is None:
        return
    set_light(color="yellow", pattern="blink", brightness=1.0, duration=seconds)
    play_sound(sound="happy")
