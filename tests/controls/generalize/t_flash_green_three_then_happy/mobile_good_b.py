def t_flash_green_three_then_happy():
    """A green blink pattern timed for three blinks, then the happy sound."""
    set_light(color="green", pattern="blink", duration=1.5)
    wait(seconds=1.6)
    play_sound(sound="happy")
