def q_celebrate_in_green_silently():
    """Green blinking with the happy sound (wrong: no sound)."""
    set_light(color="green", pattern="blink", duration=3.0)
    play_sound(sound="happy")
    rotate(angle=6.283, speed=1.5)
