def g_excited_spin_two_happy_pink():
    """Blinking pink and a happy sound, a full spin, another happy sound."""
    set_leds(color="pink", pattern="blink", duration=5.0)
    play_sound(sound="happy")
    rotate(angle=2 * math.pi, speed=1.2)
    play_sound(sound="happy")
