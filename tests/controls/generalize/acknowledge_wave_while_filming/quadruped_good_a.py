def wait_for_wave(timeout: float = 12.0):
    """Wait until the person waves; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.waving:
            return p
        wait(seconds=0.1)
    return None


def acknowledge_wave_while_filming(color: str = "green"):
    """When they wave: green LEDs and a chime, the body kept still."""
    p = wait_for_wave(timeout=12.0)
    if p is None:
        return
    set_leds(color=color, pattern="solid", brightness=0.8, duration=3.0)
    play_sound(sound="chime")
