def v_orange_just_as_long_as_sad_sound():
    """Leaves the orange light on for three seconds, well after the sound."""
    play_sound(sound="sad")
    set_light(color="orange", duration=3.0)
    wait(seconds=3.2)
