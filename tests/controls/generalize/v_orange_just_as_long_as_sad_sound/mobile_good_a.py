def v_orange_just_as_long_as_sad_sound():
    """The sad sound and a 1.2 s orange glow started together."""
    play_sound(sound="sad")
    set_light(color="orange", duration=1.2)
    wait(seconds=1.5)
