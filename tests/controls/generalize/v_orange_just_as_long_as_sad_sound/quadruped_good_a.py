def v_orange_just_as_long_as_sad_sound():
    """The sad sound and a 1.2 s orange LED glow started together."""
    play_sound(sound="sad")
    set_leds(color="orange", duration=1.2)
    wait(seconds=1.5)
