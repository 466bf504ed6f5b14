def v_orange_just_as_long_as_sad_sound():
    """Orange LEDs on with the sound, off by hand as it ends."""
    set_leds(color="orange")
    play_sound(sound="sad")
    wait(seconds=1.2)
    leds_off()
    wait(seconds=0.3)
