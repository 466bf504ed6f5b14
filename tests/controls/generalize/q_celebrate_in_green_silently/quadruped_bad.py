def q_celebrate_in_green_silently():
    """Flashes green, then pink, then yellow, waving a paw (wrong: only green)."""
    set_leds(color="green", duration=0.5)
    wait(seconds=0.7)
    set_leds(color="pink", duration=0.5)
    wait(seconds=0.7)
    set_leds(color="yellow", duration=0.5)
    wave_front_leg(times=2)
