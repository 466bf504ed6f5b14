def v_orange_just_as_long_as_sad_sound():
    """Plays the sound and only lights up orange once it is over."""
    play_sound(sound="sad")
    wait(seconds=1.2)
    set_leds(color="orange", duration=1.2)
    wait(seconds=1.4)
