def g_excited_spin_two_happy_pink():
    """Spins and flashes pink, but plays the happy sound only once (wrong: twice)."""
    set_light(color="pink", pattern="blink", duration=4.0)
    play_sound(sound="happy")
    rotate(angle=2 * math.pi, speed=1.5)
