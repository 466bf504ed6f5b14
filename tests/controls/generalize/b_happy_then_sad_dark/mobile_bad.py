def b_happy_then_sad_dark():
    """Happy sound with a yellow glow, then sad with blue (wrong: it was told no lights)."""
    set_light(color="yellow", pattern="solid", duration=1.0)
    play_sound(sound="happy")
    wait(seconds=1.1)
    set_light(color="blue", pattern="solid", duration=1.2)
    play_sound(sound="sad")
    wait(seconds=1.2)
